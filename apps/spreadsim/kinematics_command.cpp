#include <cmath>
#include <cstdio>
#include <numbers>

#include "commands.hpp"
#include "core/error.hpp"
#include "motion/equivalence.hpp"

namespace spreadsim::cli {
namespace {

struct EquivalentArguments {
  double rpm = 0.0;
  double diameter_mm = 10.0;
  double amplitude_deg = 0.0;
  double amplitude_mm = 0.0;
};

void equivalent(const EquivalentArguments& a) {
  const double radius = 0.5 * a.diameter_mm * 1e-3;
  const double speed = motion::rpm_to_surface_speed(a.rpm, radius);
  std::printf("roller diameter: %.6g mm\n", a.diameter_mm);
  std::printf("equivalent rpm: %.6g\n", a.rpm);
  std::printf("surface speed: %.6g m/s\n", speed);
  if (a.amplitude_deg > 0.0) {
    const double theta = a.amplitude_deg * std::numbers::pi / 180.0;
    std::printf("angular oscillation: amplitude %.6g deg (arc %.6g mm), frequency %.6g Hz\n",
                a.amplitude_deg, motion::arc_length_amplitude(theta, radius) * 1e3,
                motion::angular_oscillation_frequency_for_surface_speed(speed, theta, radius));
  }
  if (a.amplitude_mm > 0.0)
    std::printf("transverse oscillation: amplitude %.6g mm, frequency %.6g Hz\n", a.amplitude_mm,
                motion::transverse_frequency_for_surface_speed(speed, a.amplitude_mm * 1e-3));
}

}  // namespace

void add_kinematics_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("kinematics", "Conversions between the tool kinematics");
  cmd->require_subcommand(1);
  auto a = std::make_shared<EquivalentArguments>();
  CLI::App* eq = cmd->add_subcommand(
      "equivalent",
      "Surface speed of a counter-rotation at R rpm and the oscillation frequencies with the same "
      "peak surface speed (2 pi f theta0 R angular, 2 pi f u0 transverse)");
  eq->add_option("--rpm", a->rpm, "Equivalent rotational velocity [rpm]")
      ->required()
      ->check(CLI::PositiveNumber);
  eq->add_option("--diameter-mm", a->diameter_mm, "Roller diameter [mm] (default 10)")
      ->check(CLI::PositiveNumber);
  auto* deg =
      eq->add_option("--amplitude-deg", a->amplitude_deg, "Angular oscillation amplitude [deg]")
          ->check(CLI::PositiveNumber);
  auto* mm =
      eq->add_option("--amplitude-mm", a->amplitude_mm, "Transverse oscillation amplitude [mm]")
          ->check(CLI::PositiveNumber);
  eq->callback([a, deg, mm] {
    if (deg->count() == 0 && mm->count() == 0)
      throw Error("give --amplitude-deg, --amplitude-mm or both");
    equivalent(*a);
  });
}

}  // namespace spreadsim::cli
