#include "process/xray_conversion.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>

#include "core/error.hpp"
#include "core/format.hpp"
#include "io/report_files.hpp"
#include "xray/attenuation.hpp"
#include "xray/beam_spectrum.hpp"

namespace spreadsim::process {
namespace {

using io::absolute_path;

std::filesystem::path reference_file(const std::string& given,
                                     const std::filesystem::path& fallback, const char* option) {
  if (!given.empty()) return given;
  if (!std::filesystem::exists(fallback))
    throw Error(fallback.string() + ": reference file not found (give " + option + ")");
  return fallback;
}

ResolvedConversion from_calibration(const XrayConversionRequest& a) {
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

// The powder's attenuation tables, read once.
struct PowderTables {
  std::filesystem::path table_file, composition_file;
  xray::MassAttenuationTable table;
  xray::Composition composition;
};

PowderTables read_powder_tables(const XrayConversionRequest& a) {
  PowderTables t;
  t.table_file =
      reference_file(a.attenuation_csv, xray::default_attenuation_csv(), "--attenuation-csv");
  t.composition_file =
      reference_file(a.composition_csv, xray::default_composition_csv(), "--composition-csv");
  t.table = xray::read_mass_attenuation_table(t.table_file);
  t.composition = xray::read_composition(t.composition_file);
  return t;
}

nlohmann::json tables_record(const PowderTables& t, const XrayConversionRequest& a,
                             const xray::MixtureAttenuation& mixture) {
  return {{"density_kg_m3", a.density_kg_m3},
          {"attenuation_csv", absolute_path(t.table_file)},
          {"composition_csv", absolute_path(t.composition_file)},
          {"composition_unmodelled_wt_pct", 100.0 * mixture.unmodelled_mass_fraction},
          {"composition_unmodelled_elements", mixture.unmodelled_elements}};
}

ResolvedConversion from_attenuation(const XrayConversionRequest& a,
                                    const std::string& command_name) {
  const PowderTables t = read_powder_tables(a);
  const auto mixture = xray::mixture_mass_attenuation(t.table, t.composition, a.energy_kev);
  if (mixture.unmodelled_mass_fraction > 0.0)
    report_unmodelled(mixture, t.table_file, command_name);
  const double mu = xray::attenuation_per_m(mixture.cm2_g, a.density_kg_m3);
  nlohmann::json record = {{"depth_conversion", "beer_lambert"},
                           {"energy_kev", a.energy_kev},
                           {"mass_attenuation_cm2_g", mixture.cm2_g},
                           {"attenuation_per_mm", mu * 1e-3}};
  record.update(tables_record(t, a, mixture));
  return {xray::DepthConversion::beer_lambert(mu), record};
}

// The spectrum at the detector, and what made it, for the record.
xray::BeamSpectrum detected_spectrum(const XrayConversionRequest& a, const PowderTables& t,
                                     nlohmann::json& record) {
  xray::BeamSpectrum spectrum;
  const double lowest = t.table.energy_kev.front(), highest = t.table.energy_kev.back();
  if (!a.spectrum.empty()) {
    spectrum = xray::read_spectrum(a.spectrum);
    for (const auto& bin : spectrum.bins)
      if (bin.photons > 0.0 && (bin.energy_kev < lowest || bin.energy_kev > highest))
        throw Error(a.spectrum + ": photons at " + format_number(bin.energy_kev, "keV") +
                    ", outside the energies of " + t.table_file.string() + " (" +
                    format_number(lowest) + " to " + format_number(highest, "keV") + ")");
    record["spectrum_csv"] = absolute_path(a.spectrum);
  } else {
    if (a.anode != "w")
      throw Error("--anode " + a.anode +
                  ": only a tungsten anode (w) is modelled; give a measured spectrum with "
                  "--spectrum");
    if (a.tube_kv > highest)
      throw Error("--tube-kv " + format_number(a.tube_kv) + ": " + t.table_file.string() +
                  " reaches " + format_number(highest, "keV") +
                  "; give a table that covers the tube's spectrum (--attenuation-csv)");
    spectrum = xray::kramers_spectrum(a.tube_kv, lowest, 0.25);
    record["spectrum_model"] = "kramers";
    record["tube_kv"] = a.tube_kv;
    record["anode"] = a.anode;
    record["spectrum_lowest_kev"] = lowest;
  }
  record["filters"] = nlohmann::json::array();
  for (const auto& text : a.filters) {
    const xray::Filter filter = xray::parse_filter(text);
    xray::pass_through(spectrum, t.table, filter);
    record["filters"].push_back({{"material", filter.material},
                                 {"thickness_mm", 1e3 * filter.thickness_m},
                                 {"density_kg_m3", filter.density_kg_m3}});
  }
  record["detector_weighting"] = a.energy_integrating ? "energy-integrating" : "photon-counting";
  if (a.energy_integrating) xray::weight_by_energy(spectrum);
  if (!a.detector_response.empty()) {
    xray::weight_by_response(spectrum, a.detector_response);
    record["detector_response_csv"] = absolute_path(a.detector_response);
  }
  record["detected_mean_energy_kev"] = spectrum.mean_energy_kev();
  return spectrum;
}

ResolvedConversion from_spectrum(const XrayConversionRequest& a, const std::string& command_name) {
  const PowderTables t = read_powder_tables(a);
  nlohmann::json record = {{"depth_conversion", "polychromatic"}};
  const xray::BeamSpectrum spectrum = detected_spectrum(a, t, record);
  std::vector<xray::SpectralShare> shares;
  xray::MixtureAttenuation mixture;
  for (const auto& bin : spectrum.bins) {
    if (bin.photons <= 0.0) continue;
    mixture = xray::mixture_mass_attenuation(t.table, t.composition, bin.energy_kev);
    shares.push_back({xray::attenuation_per_m(mixture.cm2_g, a.density_kg_m3), bin.photons});
  }
  if (mixture.unmodelled_mass_fraction > 0.0)
    report_unmodelled(mixture, t.table_file, command_name);
  auto conversion = xray::DepthConversion::polychromatic(shares);
  // What the hardening does to this powder: -ln T / h near the surface and deeper.
  for (const double um : {1.0, 10.0, 100.0})
    record["effective_attenuation_per_mm_at_" + format_number(um) + "_um"] =
        -std::log(conversion.transmission(um * 1e-6)) / (um * 1e-3);
  record.update(tables_record(t, a, mixture));
  return {std::move(conversion), record};
}

}  // namespace

ResolvedConversion resolve_conversion(const XrayConversionRequest& a,
                                      const std::string& command_name) {
  for (const auto& [name, value] :
       {std::pair{"--energy-kev", a.energy_kev}, std::pair{"--tube-kv", a.tube_kv}})
    if (!(value >= 0.0))
      throw Error(std::string(name) + " " + format_number(value) + ": must be positive");
  if (!(a.density_kg_m3 > 0.0))
    throw Error("--density-kg-m3 " + format_number(a.density_kg_m3) + ": must be positive");
  const int sources =
      (a.energy_kev > 0.0) + !a.calibration.empty() + !a.spectrum.empty() + (a.tube_kv > 0.0);
  if (sources > 1)
    throw Error(
        "--energy-kev, --calibration, --spectrum and --tube-kv exclude each other: give one");
  const bool polychromatic = !a.spectrum.empty() || a.tube_kv > 0.0;
  if (!polychromatic &&
      (!a.filters.empty() || a.energy_integrating || !a.detector_response.empty()))
    throw Error(
        "--filter, --energy-integrating and --detector-response shape a polychromatic "
        "beam: give --spectrum or --tube-kv with them");
  if (polychromatic) return from_spectrum(a, command_name);
  if (!a.calibration.empty()) return from_calibration(a);
  if (a.energy_kev > 0.0) return from_attenuation(a, command_name);
  throw Error(
      "give --energy-kev (Beer-Lambert at an effective energy), --calibration (a curve), or "
      "--spectrum / --tube-kv (a polychromatic beam)");
}

}  // namespace spreadsim::process
