#include "xray_options.hpp"

namespace spreadsim::cli {

void add_conversion_options(CLI::App* cmd, process::XrayConversionRequest& a) {
  auto* energy =
      cmd->add_option("--energy-kev", a.energy_kev,
                      "Effective beam energy: Beer-Lambert with the alloy's mu/rho [keV]")
          ->check(CLI::PositiveNumber);
  auto* calibration =
      cmd->add_option("--calibration", a.calibration,
                      "Calibration curve CSV transmission,effective_depth_um (polychromatic beam)")
          ->check(CLI::ExistingFile);
  auto* spectrum = cmd->add_option("--spectrum", a.spectrum,
                                   "Polychromatic beam: spectrum CSV energy_kev,relative_photons")
                       ->check(CLI::ExistingFile);
  auto* tube =
      cmd->add_option("--tube-kv", a.tube_kv,
                      "Polychromatic beam: a tube's bremsstrahlung (Kramers' law) at this voltage")
          ->check(CLI::PositiveNumber);
  const std::vector<CLI::Option*> sources{energy, calibration, spectrum, tube};
  for (std::size_t i = 0; i < sources.size(); ++i)
    for (std::size_t j = i + 1; j < sources.size(); ++j) sources[i]->excludes(sources[j]);
  cmd->add_option("--anode", a.anode, "Tube anode for --tube-kv (w, tungsten)")
      ->capture_default_str();
  cmd->add_option("--filter", a.filters,
                  "A slab in the beam, MATERIAL:MM[:KG_M3] (repeatable; e.g. the build plate, "
                  "al:2)")
      ->allow_extra_args(false);
  cmd->add_flag("--energy-integrating", a.energy_integrating,
                "The detector's signal grows with photon energy (default: photon counting)");
  cmd->add_option("--detector-response", a.detector_response,
                  "Detector response CSV energy_kev,response (relative signal per photon)")
      ->check(CLI::ExistingFile);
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

}  // namespace spreadsim::cli
