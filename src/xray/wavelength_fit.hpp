#pragma once
// The defect wavelength across runs (paper.tex, "wavelengths at peak variance ... closely follow
// a fit of C_f / (f A)"): least squares of lambda = C_f x with x = 1 / (f A), one run per row.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <vector>

namespace spreadsim::xray {

struct WavelengthRun {
  double frequency_hz = 0.0, amplitude_um = 0.0, wavelength_mm = 0.0;
  std::optional<double> traverse_velocity_mm_s;
};
// Columns frequency_hz, amplitude_um, wavelength_mm, and traverse_velocity_mm_s if present
// (others ignored). A row without one of the three is skipped (a study's summary.csv holds other
// kinematics); the values given must be positive.
std::vector<WavelengthRun> read_wavelength_runs(const std::filesystem::path& file);

struct WavelengthFit {
  std::size_t runs = 0;
  double c_f_mm_um_per_s = 0.0;  // lambda [mm] = C_f / (f [Hz] A [um]); 1 mm um/s = 1e-9 m^2/s
  double c_f_std_error_mm_um_per_s = 0.0;  // from the residuals, n - 1 degrees of freedom
  double r_squared = 0.0;                  // 1 - SS_res / SS_tot, SS_tot about the mean wavelength
};
// Throws for fewer than two runs (no residual to estimate the uncertainty from).
WavelengthFit fit_wavelength(const std::vector<WavelengthRun>& runs);

// One fit per traverse velocity of two runs or more, slowest first (runs without a velocity
// left out): the study tested C_f at one velocity only, so whether it depends on the velocity is
// open.
struct VelocityFit {
  double traverse_velocity_mm_s = 0.0;
  WavelengthFit fit;
};
std::vector<VelocityFit> fit_wavelength_by_velocity(const std::vector<WavelengthRun>& runs);

}  // namespace spreadsim::xray
