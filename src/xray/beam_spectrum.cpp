#include "xray/beam_spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/csv_table.hpp"
#include "core/error.hpp"
#include "core/format.hpp"
#include "xray/interpolation.hpp"

namespace spreadsim::xray {
namespace {

void require_some_photons(const BeamSpectrum& spectrum, const std::string& source) {
  const bool any = std::any_of(spectrum.bins.begin(), spectrum.bins.end(),
                               [](const SpectrumBin& b) { return b.photons > 0.0; });
  if (!any) throw Error(source + ": the spectrum has no photons");
}

// Room-temperature densities of the attenuation table's materials (the alloy's is the study's).
double known_density_kg_m3(const std::string& material) {
  static const std::map<std::string, double> density{
      {"al", 2699.0}, {"ti", 4506.0}, {"v", 6110.0}, {"ti6al4v", 4430.0}};
  const auto found = density.find(material);
  if (found == density.end())
    throw Error("--filter " + material + ": no known density; give it as " + material +
                ":MM:KG_M3");
  return found->second;
}

double positive_number(const std::string& text, const std::string& what, const std::string& in) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !(value > 0.0) || !std::isfinite(value))
    throw Error("--filter " + in + ": " + what + " '" + text + "' is not a positive number");
  return value;
}

}  // namespace

double BeamSpectrum::mean_energy_kev() const {
  double photons = 0.0, energy = 0.0;
  for (const auto& b : bins) {
    photons += b.photons;
    energy += b.photons * b.energy_kev;
  }
  return energy / photons;
}

BeamSpectrum read_spectrum(const std::filesystem::path& file) {
  const CsvTable csv(file);
  const std::size_t e = csv.column("energy_kev"), n = csv.column("relative_photons");
  BeamSpectrum spectrum;
  for (const auto& row : csv.rows()) {
    const SpectrumBin bin{csv.number(row, e), csv.number(row, n)};
    if (!(bin.energy_kev > 0.0)) throw Error(csv.where(row) + ": energy_kev must be positive");
    if (!spectrum.bins.empty() && !(bin.energy_kev > spectrum.bins.back().energy_kev))
      throw Error(csv.where(row) + ": energy_kev must grow from row to row");
    if (!(bin.photons >= 0.0)) throw Error(csv.where(row) + ": relative_photons must be >= 0");
    spectrum.bins.push_back(bin);
  }
  require_some_photons(spectrum, file.string());
  return spectrum;
}

BeamSpectrum kramers_spectrum(double tube_kv, double lowest_kev, double bin_kev) {
  if (!(tube_kv > lowest_kev))
    throw Error("--tube-kv " + format_number(tube_kv) +
                ": a tube must run above the lowest energy of the attenuation table (" +
                format_number(lowest_kev) + " keV)");
  BeamSpectrum spectrum;
  const auto bins = static_cast<long>(std::ceil((tube_kv - lowest_kev) / bin_kev));
  const double width = (tube_kv - lowest_kev) / static_cast<double>(bins);
  for (long k = 0; k < bins; ++k) {
    const double energy = lowest_kev + (static_cast<double>(k) + 0.5) * width;
    spectrum.bins.push_back({energy, width * (tube_kv - energy) / energy});
  }
  return spectrum;
}

Filter parse_filter(const std::string& text) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t colon; (colon = text.find(':', start)) != std::string::npos; start = colon + 1)
    parts.push_back(text.substr(start, colon - start));
  parts.push_back(text.substr(start));
  if (parts.size() < 2 || parts.size() > 3 || parts[0].empty())
    throw Error("--filter " + text + ": give MATERIAL:MM or MATERIAL:MM:KG_M3 (e.g. al:2)");
  const std::string material = lower_case(parts[0]);
  const double mm = positive_number(parts[1], "thickness", text);
  const double density = parts.size() == 3 ? positive_number(parts[2], "density", text)
                                           : known_density_kg_m3(material);
  return {material, 1e-3 * mm, density};
}

void pass_through(BeamSpectrum& spectrum, const MassAttenuationTable& table, const Filter& filter) {
  for (auto& bin : spectrum.bins) {
    const double mu = attenuation_per_m(
        mass_attenuation_cm2_g(table, filter.material, bin.energy_kev), filter.density_kg_m3);
    bin.photons *= std::exp(-mu * filter.thickness_m);
  }
  require_some_photons(spectrum, "--filter " + filter.material);
}

void weight_by_energy(BeamSpectrum& spectrum) {
  for (auto& bin : spectrum.bins) bin.photons *= bin.energy_kev;
}

void weight_by_response(BeamSpectrum& spectrum, const std::filesystem::path& response_csv) {
  const CsvTable csv(response_csv);
  const std::vector<double> energy = csv.numbers("energy_kev"), response = csv.numbers("response");
  if (energy.size() < 2) throw Error(response_csv.string() + ": needs at least two rows");
  for (std::size_t k = 0; k < energy.size(); ++k) {
    if (k > 0 && !(energy[k] > energy[k - 1]))
      throw Error(csv.where(k) + ": energy_kev must grow from row to row");
    if (!(response[k] >= 0.0)) throw Error(csv.where(k) + ": response must be >= 0");
  }
  for (auto& bin : spectrum.bins) {
    if (bin.energy_kev < energy.front() || bin.energy_kev > energy.back())
      throw Error(response_csv.string() + ": no response at " +
                  format_number(bin.energy_kev, "keV") + " (rows span " +
                  format_number(energy.front()) + "-" + format_number(energy.back(), "keV") + ")");
    bin.photons *= piecewise_linear(energy, response, bin.energy_kev);
  }
  require_some_photons(spectrum, response_csv.string());
}

}  // namespace spreadsim::xray
