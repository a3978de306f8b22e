#include "xray_options.hpp"

#include <filesystem>
#include <iostream>

#include "core/error.hpp"
#include "core/format.hpp"
#include "xray/attenuation.hpp"

namespace spreadsim::cli {
namespace {

std::filesystem::path reference_file(const std::string& given,
                                     const std::filesystem::path& fallback, const char* option) {
  if (!given.empty()) return given;
  if (!std::filesystem::exists(fallback))
    throw Error(fallback.string() + ": reference file not found (give " + option + ")");
  return fallback;
}

ResolvedConversion from_calibration(const ConversionArguments& a) {
  return {xray::DepthConversion::calibration(xray::read_calibration(a.calibration), a.calibration),
          {{"depth_conversion", "calibration"}, {"calibration_csv", absolute_path(a.calibration)}}};
}

void report_unmodelled(const xray::MixtureAttenuation& m, const std::filesystem::path& table,
                       const std::string& command_name) {
  std::string elements;
  for (const auto& e : m.unmodelled_elements) elements += (elements.empty() ? "" : ", ") + e;
  std::cerr << "spreadsim xray " << command_name << ": "
            << format_number(100.0 * m.unmodelled_mass_fraction) << " wt% of the alloy ("
            << elements << ") is not in " << table.string()
            << "; it is given the mean mu/rho of the listed elements\n";
}

ResolvedConversion from_attenuation(const ConversionArguments& a, const std::string& command_name) {
  const auto table_file =
      reference_file(a.attenuation_csv, xray::default_attenuation_csv(), "--attenuation-csv");
  const auto composition_file =
      reference_file(a.composition_csv, xray::default_composition_csv(), "--composition-csv");
  const auto mixture =
      xray::mixture_mass_attenuation(xray::read_mass_attenuation_table(table_file),
                                     xray::read_composition(composition_file), a.energy_kev);
  if (mixture.unmodelled_mass_fraction > 0.0) report_unmodelled(mixture, table_file, command_name);
  const double mu = xray::attenuation_per_m(mixture.cm2_g, a.density_kg_m3);
  return {xray::DepthConversion::beer_lambert(mu),
          {{"depth_conversion", "beer_lambert"},
           {"energy_kev", a.energy_kev},
           {"mass_attenuation_cm2_g", mixture.cm2_g},
           {"density_kg_m3", a.density_kg_m3},
           {"attenuation_per_mm", mu * 1e-3},
           {"attenuation_csv", absolute_path(table_file)},
           {"composition_csv", absolute_path(composition_file)},
           {"composition_unmodelled_wt_pct", 100.0 * mixture.unmodelled_mass_fraction},
           {"composition_unmodelled_elements", mixture.unmodelled_elements}}};
}

}  // namespace

void add_conversion_options(CLI::App* cmd, ConversionArguments& a) {
  auto* energy =
      cmd->add_option("--energy-kev", a.energy_kev,
                      "Effective beam energy: Beer-Lambert with the alloy's mu/rho [keV]")
          ->check(CLI::PositiveNumber);
  auto* calibration =
      cmd->add_option("--calibration", a.calibration,
                      "Calibration curve CSV transmission,effective_depth_um (polychromatic beam)")
          ->check(CLI::ExistingFile);
  energy->excludes(calibration);
  cmd->add_option("--density-kg-m3", a.density_kg_m3,
                  "Density of the fully dense alloy [kg/m^3] (default 4430, Ti-6Al-4V)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--attenuation-csv", a.attenuation_csv,
                  "Element mu/rho table (default: data/reference/xray_mass_attenuation.csv)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--composition-csv", a.composition_csv,
                  "Alloy composition element,wt_pct (default: data/reference/ti64_composition.csv)")
      ->check(CLI::ExistingFile);
}

std::string absolute_path(const std::filesystem::path& file) {
  return std::filesystem::absolute(file).lexically_normal().string();
}

ResolvedConversion resolve_conversion(const ConversionArguments& a,
                                      const std::string& command_name) {
  if (!a.calibration.empty()) return from_calibration(a);
  if (a.energy_kev > 0.0) return from_attenuation(a, command_name);
  throw Error("give --energy-kev (Beer-Lambert at an effective energy) or --calibration (a curve)");
}

}  // namespace spreadsim::cli
