#pragma once
// The pieces the xray sub-commands share: how transmission becomes effective depth (the
// --energy-kev / --calibration / --spectrum / --tube-kv options and what they resolve to) and
// their registration.
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "xray/depth_conversion.hpp"

namespace spreadsim::cli {

struct ConversionArguments {
  double energy_kev = 0.0;
  std::string calibration;
  double density_kg_m3 = 4430.0;
  std::string attenuation_csv, composition_csv;
  // A polychromatic beam: a spectrum file or a tube's bremsstrahlung, then its filters and the
  // detector's response.
  std::string spectrum;
  double tube_kv = 0.0;
  std::string anode = "w";
  std::vector<std::string> filters;
  bool energy_integrating = false;
  std::string detector_response;
};

void add_conversion_options(CLI::App* command, ConversionArguments& arguments);

struct ResolvedConversion {
  xray::DepthConversion conversion;
  nlohmann::json record;  // what was used: files, energy, mu/rho, density (for the JSON reports)
};
// Reads the tables or the curve; throws unless exactly one of --energy-kev, --calibration,
// --spectrum and --tube-kv is given. Says on stderr how much of the composition the attenuation
// table does not list.
ResolvedConversion resolve_conversion(const ConversionArguments& arguments,
                                      const std::string& command_name);

// The absolute, normalised path, as the JSON reports record input files.
std::string absolute_path(const std::filesystem::path& file);

void add_xray_analyze_command(CLI::App& xray);
void add_xray_simulate_command(CLI::App& xray);
void add_xray_analyze_set_command(CLI::App& xray);

}  // namespace spreadsim::cli
