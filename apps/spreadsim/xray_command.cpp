// spreadsim xray: measured layers from X-ray transmission images (analyze, analyze-set for image
// sets), the images of a simulated layer (simulate), and the defect-wavelength fit across runs
// (fit-wavelength).
#include <iostream>

#include "commands.hpp"
#include "xray/wavelength_fit.hpp"
#include "xray_options.hpp"

namespace spreadsim::cli {
namespace {

void fit_wavelength(const std::string& runs_csv) {
  const auto runs = xray::read_wavelength_runs(runs_csv);
  const auto fit = xray::fit_wavelength(runs);
  // 1 mm um / s = 1e-3 m 1e-6 m / s.
  std::cout << "model: wavelength_mm = c_f / (frequency_hz * amplitude_um)\n"
            << "runs: " << fit.runs << "\n"
            << "c_f_mm_um_per_s: " << fit.c_f_mm_um_per_s << "\n"
            << "c_f_std_error_mm_um_per_s: " << fit.c_f_std_error_mm_um_per_s << "\n"
            << "c_f_m2_per_s: " << fit.c_f_mm_um_per_s * 1e-9 << "\n"
            << "r_squared: " << fit.r_squared << "\n";
  const auto by_velocity = xray::fit_wavelength_by_velocity(runs);
  if (by_velocity.size() < 2) return;
  std::cout << "by traverse velocity (the runs of two or more at each):\n";
  for (const auto& v : by_velocity)
    std::cout << "traverse_velocity_mm_s: " << v.traverse_velocity_mm_s << ", runs: " << v.fit.runs
              << ", c_f_mm_um_per_s: " << v.fit.c_f_mm_um_per_s
              << ", c_f_std_error_mm_um_per_s: " << v.fit.c_f_std_error_mm_um_per_s
              << ", r_squared: " << v.fit.r_squared << "\n";
}

void add_fit_wavelength_command(CLI::App& xray) {
  auto runs = std::make_shared<std::string>();
  CLI::App* cmd = xray.add_subcommand(
      "fit-wavelength",
      "Least-squares fit of the defect wavelength across runs: lambda = C_f / (f A)");
  cmd->add_option("runs", *runs,
                  "CSV with columns frequency_hz, amplitude_um, wavelength_mm and optionally "
                  "traverse_velocity_mm_s (then one fit per velocity too)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->callback([runs] { fit_wavelength(*runs); });
}

}  // namespace

void add_xray_command(CLI::App& app) {
  CLI::App* xray = app.add_subcommand(
      "xray", "X-ray transmission images: measured layers, simulated images, wavelength fit");
  xray->require_subcommand(1);
  add_xray_analyze_command(*xray);
  add_xray_analyze_set_command(*xray);
  add_xray_simulate_command(*xray);
  add_fit_wavelength_command(*xray);
}

}  // namespace spreadsim::cli
