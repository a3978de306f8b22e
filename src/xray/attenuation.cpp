#include "xray/attenuation.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "core/csv_table.hpp"
#include "core/data_dir.hpp"
#include "core/error.hpp"
#include "core/format.hpp"
#include "xray/interpolation.hpp"

namespace spreadsim::xray {

std::string lower_case(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

namespace {

void check_energies(const CsvTable& csv, const std::vector<double>& energy) {
  if (energy.size() < 2) throw Error(csv.file().string() + ": needs at least two energies");
  for (std::size_t k = 0; k < energy.size(); ++k) {
    if (!(energy[k] > 0.0)) throw Error(csv.where(csv.rows()[k]) + ": energy_kev must be positive");
    if (k > 0 && !(energy[k] > energy[k - 1]))
      throw Error(csv.where(csv.rows()[k]) + ": energy_kev must increase from row to row");
  }
}

}  // namespace

std::filesystem::path default_attenuation_csv() {
  return (reference_dir() / "xray_mass_attenuation.csv").lexically_normal();
}
std::filesystem::path default_composition_csv() {
  return (reference_dir() / "ti64_composition.csv").lexically_normal();
}

MassAttenuationTable read_mass_attenuation_table(const std::filesystem::path& file) {
  const CsvTable csv(file);
  MassAttenuationTable table{file, {}, {}};
  const std::size_t energy_column = csv.column("energy_kev");
  for (const auto& row : csv.rows()) table.energy_kev.push_back(csv.number(row, energy_column));
  check_energies(csv, table.energy_kev);
  for (std::size_t c = 0; c < csv.header().size(); ++c) {
    if (c == energy_column) continue;
    auto& values = table.cm2_g[lower_case(csv.header()[c])];
    for (const auto& row : csv.rows()) {
      values.push_back(csv.number(row, c));
      if (!(values.back() > 0.0))
        throw Error(csv.where(row) + ": column '" + csv.header()[c] + "' must be positive");
    }
  }
  return table;
}

double mass_attenuation_cm2_g(const MassAttenuationTable& table, const std::string& material,
                              double energy_kev) {
  const auto it = table.cm2_g.find(lower_case(material));
  if (it == table.cm2_g.end())
    throw Error(table.file.string() + ": no column for '" + material + "'");
  const auto& e = table.energy_kev;
  if (!(energy_kev >= e.front() && energy_kev <= e.back()))
    throw Error(table.file.string() + ": energy " + format_number(energy_kev, "keV") +
                " outside the table (" + format_number(e.front()) + " to " +
                format_number(e.back(), "keV"));
  // Between absorption edges mu/rho follows a power of E, so straight lines in log-log.
  std::vector<double> log_e(e.size()), log_mu(e.size());
  for (std::size_t k = 0; k < e.size(); ++k) {
    log_e[k] = std::log(e[k]);
    log_mu[k] = std::log(it->second[k]);
  }
  return std::exp(piecewise_linear(log_e, log_mu, std::log(energy_kev)));
}

Composition read_composition(const std::filesystem::path& file) {
  const CsvTable csv(file);
  const std::size_t element = csv.column("element"), wt = csv.column("wt_pct");
  Composition composition{file, {}};
  double listed_pct = 0.0;
  std::size_t balance = csv.rows().size();
  for (std::size_t k = 0; k < csv.rows().size(); ++k) {
    const auto& row = csv.rows()[k];
    composition.entries.push_back({row.cells[element], 0.0});
    if (lower_case(row.cells[wt]) == "balance") {
      if (balance != csv.rows().size())
        throw Error(csv.where(row) + ": a second 'balance' element");
      balance = k;
      continue;
    }
    const double pct = csv.number(row, wt);
    if (!(pct >= 0.0)) throw Error(csv.where(row) + ": wt_pct must not be negative");
    composition.entries.back().mass_fraction = pct / 100.0;
    listed_pct += pct;
  }
  if (composition.entries.empty()) throw Error(file.string() + ": no elements");
  if (balance < composition.entries.size()) {
    if (listed_pct > 100.0)
      throw Error(file.string() + ": the elements other than the balance exceed 100 wt%");
    composition.entries[balance].mass_fraction = (100.0 - listed_pct) / 100.0;
  } else if (std::abs(listed_pct - 100.0) > 0.5) {
    throw Error(file.string() + ": weight percentages sum to " + format_number(listed_pct) +
                ", not 100 (or name one element 'balance')");
  }
  return composition;
}

MixtureAttenuation mixture_mass_attenuation(const MassAttenuationTable& table,
                                            const Composition& composition, double energy_kev) {
  MixtureAttenuation m;
  double modelled = 0.0, sum = 0.0;
  for (const auto& entry : composition.entries) {
    if (!table.cm2_g.contains(lower_case(entry.element))) {
      m.unmodelled_mass_fraction += entry.mass_fraction;
      m.unmodelled_elements.push_back(entry.element);
      continue;
    }
    modelled += entry.mass_fraction;
    sum += entry.mass_fraction * mass_attenuation_cm2_g(table, entry.element, energy_kev);
  }
  if (!(modelled > 0.0))
    throw Error(composition.file.string() + ": none of its elements is in " + table.file.string());
  m.cm2_g = sum / modelled;
  return m;
}

}  // namespace spreadsim::xray
