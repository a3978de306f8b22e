#include "xray/image_set.hpp"

#include <cstdio>
#include <set>
#include <tuple>

#include "core/csv_table.hpp"
#include "core/error.hpp"
#include "core/format.hpp"

namespace spreadsim::xray {
namespace {

// A cell of an optional column: none when the column is absent or the cell empty.
std::optional<double> optional_number(const CsvTable& csv, const CsvRow& row,
                                      const std::string& column) {
  if (!csv.has_column(column)) return std::nullopt;
  const std::size_t c = csv.column(column);
  if (row.cells[c].empty()) return std::nullopt;
  return csv.number(row, c);
}

std::filesystem::path image(const CsvTable& csv, const CsvRow& row, const std::string& column) {
  const std::string& cell = row.cells[csv.column(column)];
  if (cell.empty()) throw Error(csv.where(row) + ": column '" + column + "' is empty");
  const std::filesystem::path path = (csv.file().parent_path() / cell).lexically_normal();
  if (!std::filesystem::is_regular_file(path))
    throw Error(csv.where(row) + ": column '" + column + "': " + path.string() + " not found");
  return path;
}

// What makes rows one set; an absent value is its own value.
using SetKey =
    std::tuple<std::optional<double>, std::optional<double>, std::optional<double>, double>;
SetKey key_of(const ManifestRow& r) {
  return {r.frequency_hz, r.amplitude_um, r.traverse_velocity_mm_s, r.nominal_thickness_um};
}

}  // namespace

std::vector<ManifestRow> read_image_manifest(const std::filesystem::path& file) {
  const CsvTable csv(file);
  for (const char* required : {"powder", "bare", "nominal_thickness_um", "repeat"})
    csv.column(required);  // throws naming the columns the file has
  std::vector<ManifestRow> rows;
  for (const CsvRow& row : csv.rows()) {
    ManifestRow r;
    r.where = csv.where(row);
    r.powder = image(csv, row, "powder");
    r.bare = image(csv, row, "bare");
    if (csv.has_column("dark") && !row.cells[csv.column("dark")].empty())
      r.dark = image(csv, row, "dark");
    r.frequency_hz = optional_number(csv, row, "frequency_hz");
    r.amplitude_um = optional_number(csv, row, "amplitude_um");
    r.traverse_velocity_mm_s = optional_number(csv, row, "traverse_velocity_mm_s");
    r.nominal_thickness_um = csv.number(row, csv.column("nominal_thickness_um"));
    if (!(r.nominal_thickness_um > 0.0))
      throw Error(r.where + ": nominal_thickness_um must be positive");
    r.repeat = row.cells[csv.column("repeat")];
    if (r.repeat.empty()) throw Error(r.where + ": column 'repeat' is empty");
    rows.push_back(std::move(r));
  }
  if (rows.empty()) throw Error(file.string() + ": no image pairs");
  for (const ParameterSet& set : parameter_sets(rows)) {
    std::set<std::string> repeats;
    for (const std::size_t k : set.rows)
      if (!repeats.insert(rows[k].repeat).second)
        throw Error(rows[k].where + ": repeat '" + rows[k].repeat +
                    "' is given twice for the same parameters");
  }
  return rows;
}

std::vector<ParameterSet> parameter_sets(const std::vector<ManifestRow>& rows) {
  std::vector<ParameterSet> sets;
  std::vector<SetKey> keys;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const SetKey key = key_of(rows[k]);
    std::size_t s = 0;
    while (s < keys.size() && keys[s] != key) ++s;
    if (s == keys.size()) {
      keys.push_back(key);
      char name[32];
      std::snprintf(name, sizeof name, "set_%02zu", s + 1);
      sets.push_back({name, {}});
    }
    sets[s].rows.push_back(k);
  }
  return sets;
}

analysis::MapSummary summarise_set(const std::string& set_name,
                                   const std::vector<const analysis::Map2D*>& depth_maps,
                                   const std::vector<const analysis::RadialSpectrum*>& spectra,
                                   const analysis::MapStatisticsSettings& settings) {
  if (depth_maps.empty() || spectra.size() != depth_maps.size())
    throw Error(set_name + ": no repeats to summarise");
  analysis::MapSummary s;
  analysis::Map2D pooled;
  for (const analysis::Map2D* map : depth_maps)
    pooled.values.insert(pooled.values.end(), map->values.begin(), map->values.end());
  pooled.nx = pooled.values.size();
  pooled.ny = 1;
  s.statistics = analysis::coverage_statistics(pooled, settings.coverage_threshold_m);
  s.distribution = analysis::value_distribution(pooled);

  s.spectrum = *spectra.front();
  for (std::size_t r = 1; r < spectra.size(); ++r) {
    const analysis::RadialSpectrum& other = *spectra[r];
    if (other.frequency.size() != s.spectrum.frequency.size() || other.df != s.spectrum.df)
      throw Error(set_name + ": its repeats' images differ in size or pixel, so their spectra " +
                  "cannot be averaged ring by ring (crop them alike with --roi)");
    for (std::size_t k = 0; k < other.frequency.size(); ++k) {
      s.spectrum.total[k] += other.total[k];
      s.spectrum.spreading[k] += other.spreading[k];
      s.spectrum.transverse[k] += other.transverse[k];
    }
  }
  const double share = 1.0 / static_cast<double>(spectra.size());
  for (std::vector<double>* density :
       {&s.spectrum.total, &s.spectrum.spreading, &s.spectrum.transverse})
    for (double& v : *density) v *= share;
  analysis::find_peak_wavelengths(s, settings);
  return s;
}

}  // namespace spreadsim::xray
