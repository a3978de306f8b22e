#include "xray/wavelength_fit.hpp"

#include <cmath>
#include <map>

#include "core/csv_table.hpp"
#include "core/error.hpp"

namespace spreadsim::xray {

std::vector<WavelengthRun> read_wavelength_runs(const std::filesystem::path& file) {
  const CsvTable csv(file);
  const std::size_t f = csv.column("frequency_hz"), a = csv.column("amplitude_um"),
                    l = csv.column("wavelength_mm");
  const bool velocities = csv.has_column("traverse_velocity_mm_s");
  const std::size_t v = velocities ? csv.column("traverse_velocity_mm_s") : 0;
  std::vector<WavelengthRun> runs;
  for (const auto& row : csv.rows()) {
    // A study's summary.csv holds cases of other kinematics, and unfinished ones: no such row
    // has a frequency, amplitude and wavelength all three.
    if (row.cells[f].empty() || row.cells[a].empty() || row.cells[l].empty()) continue;
    runs.push_back({csv.number(row, f), csv.number(row, a), csv.number(row, l), std::nullopt});
    const auto& r = runs.back();
    if (!(r.frequency_hz > 0.0 && r.amplitude_um > 0.0 && r.wavelength_mm > 0.0))
      throw Error(csv.where(row) + ": frequency, amplitude and wavelength must be positive");
    if (velocities && !row.cells[v].empty())
      runs.back().traverse_velocity_mm_s = csv.number(row, v);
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

std::vector<VelocityFit> fit_wavelength_by_velocity(const std::vector<WavelengthRun>& runs) {
  std::map<double, std::vector<WavelengthRun>> by_velocity;
  for (const auto& r : runs)
    if (r.traverse_velocity_mm_s) by_velocity[*r.traverse_velocity_mm_s].push_back(r);
  std::vector<VelocityFit> fits;
  for (const auto& [velocity, group] : by_velocity)
    if (group.size() >= 2) fits.push_back({velocity, fit_wavelength(group)});
  return fits;
}

}  // namespace spreadsim::xray
