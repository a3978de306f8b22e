#pragma once
// How transmission becomes effective depth, as the X-ray commands and the Python module ask for
// it (an effective energy, a calibration curve, or a polychromatic beam: a spectrum file or a
// tube's bremsstrahlung, filters and the detector's response), and what that resolves to.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "xray/depth_conversion.hpp"

namespace spreadsim::process {

// The CLI's --energy-kev, --calibration, --spectrum, --tube-kv, --anode, --filter,
// --energy-integrating, --detector-response, --density-kg-m3, --attenuation-csv and
// --composition-csv; errors name them so.
struct XrayConversionRequest {
  double energy_kev = 0.0;
  std::string calibration;
  double density_kg_m3 = 4430.0;
  std::string attenuation_csv, composition_csv;
  std::string spectrum;
  double tube_kv = 0.0;
  std::string anode = "w";
  std::vector<std::string> filters;
  bool energy_integrating = false;
  std::string detector_response;
};

struct ResolvedConversion {
  xray::DepthConversion conversion;
  nlohmann::json record;  // what was used: files, energy, mu/rho, density (for the JSON reports)
};
// Reads the tables or the curve; throws unless exactly one of an energy, a calibration, a
// spectrum and a tube voltage is given. Says on stderr how much of the composition the
// attenuation table does not list, naming `command_name`.
ResolvedConversion resolve_conversion(const XrayConversionRequest& request,
                                      const std::string& command_name);

}  // namespace spreadsim::process
