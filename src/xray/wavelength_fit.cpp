#include "xray/wavelength_fit.hpp"

#include <cmath>

#include "core/csv_table.hpp"
#include "core/error.hpp"

namespace spreadsim::xray {

std::vector<WavelengthRun> read_wavelength_runs(const std::filesystem::path& file) {
  const CsvTable csv(file);
  const std::size_t f = csv.column("frequency_hz"), a = csv.column("amplitude_um"),
                    l = csv.column("wavelength_mm");
  std::vector<WavelengthRun> runs;
  for (const auto& row : csv.rows()) {
    // A study's summary.csv holds cases of other kinematics, and unfinished ones: no such row
    // has a frequency, amplitude and wavelength all three.
    if (row.cells[f].empty() || row.cells[a].empty() || row.cells[l].empty()) continue;
    runs.push_back({csv.number(row, f), csv.number(row, a), csv.number(row, l)});
    const auto& r = runs.back();
    if (!(r.frequency_hz > 0.0 && r.amplitude_um > 0.0 && r.wavelength_mm > 0.0))
      throw Error(csv.where(row) + ": frequency, amplitude and wavelength must be positive");
  }
  return runs;
}

WavelengthFit fit_wavelength(const std::vector<WavelengthRun>& runs) {
  if (runs.size() < 2) throw Error("wavelength fit: needs at least two runs");
  // Through the origin: C = sum(x lambda) / sum(x^2) minimises sum (lambda - C x)^2.
  double xx = 0.0, xl = 0.0, mean = 0.0;
  for (const auto& r : runs) {
    const double x = 1.0 / (r.frequency_hz * r.amplitude_um);
    xx += x * x;
    xl += x * r.wavelength_mm;
    mean += r.wavelength_mm;
  }
  const double n = static_cast<double>(runs.size());
  mean /= n;
  WavelengthFit fit{runs.size(), xl / xx, 0.0, 0.0};
  double residual = 0.0, total = 0.0;
  for (const auto& r : runs) {
    const double x = 1.0 / (r.frequency_hz * r.amplitude_um);
    residual += std::pow(r.wavelength_mm - fit.c_f_mm_um_per_s * x, 2);
    total += std::pow(r.wavelength_mm - mean, 2);
  }
  fit.c_f_std_error_mm_um_per_s = std::sqrt(residual / (n - 1.0) / xx);
  fit.r_squared = total > 0.0 ? 1.0 - residual / total : 1.0;
  return fit;
}

}  // namespace spreadsim::xray
