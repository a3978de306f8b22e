// Equivalent surface speeds of the kinematics against the reference study's table of equivalent
// maximal rotational velocities (reference/oscillation_equivalence.csv: 1 degree of angular
// oscillation on a 10 mm roller == 0.087 mm of transverse oscillation).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include "core/csv_table.hpp"
#include "core/error.hpp"
#include "motion/equivalence.hpp"
#include "spreadsim/build_info.hpp"

namespace spreadsim::motion {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
constexpr double kStudyTransverseAmplitude_m = 0.087e-3;  // paper.tex, "Computational Results"
constexpr double kTolerance = 0.005;                      // the table's rounding: 0.5 %

std::filesystem::path reference(const std::string& name) {
  return std::filesystem::path(build_info::reference_dir) / name;
}

// The simulated roller's radius from reference/experiment_setup.csv (item,value,unit).
double simulation_roller_radius_m() {
  const auto table = CsvTable::read(reference("experiment_setup.csv"));
  const auto items = table.texts("item"), values = table.texts("value");
  for (std::size_t r = 0; r < items.size(); ++r)
    if (items[r] == "roller_diameter_simulation") return 0.5e-3 * std::stod(values[r]);
  throw Error("experiment_setup.csv: no roller_diameter_simulation");
}

TEST(Equivalence, OneDegreeOnTheTenMillimetreRollerIsPointZeroEightSevenMillimetres) {
  const double radius_m = simulation_roller_radius_m();
  ASSERT_DOUBLE_EQ(radius_m, 5e-3);
  EXPECT_NEAR(arc_length_amplitude(kDegree, radius_m) / kStudyTransverseAmplitude_m, 1.0,
              kTolerance);
}

TEST(Equivalence, ReproducesTheStudysFrequencyForEachEquivalentRpm) {
  const double radius_m = simulation_roller_radius_m();
  const auto table = CsvTable::read(reference("oscillation_equivalence.csv"));
  const auto rpm = table.numbers("equivalent_rpm"), frequency_hz = table.numbers("frequency_hz");
  ASSERT_EQ(rpm.size(), 7u);
  for (std::size_t r = 0; r < rpm.size(); ++r) {
    const double speed_m_s = rpm_to_surface_speed(rpm[r], radius_m);
    EXPECT_NEAR(transverse_frequency_for_surface_speed(speed_m_s, kStudyTransverseAmplitude_m) /
                    frequency_hz[r],
                1.0, kTolerance)
        << rpm[r] << " rpm";
    EXPECT_NEAR(angular_oscillation_frequency_for_surface_speed(speed_m_s, kDegree, radius_m) /
                    frequency_hz[r],
                1.0, kTolerance)
        << rpm[r] << " rpm";
  }
}

TEST(Equivalence, SurfaceSpeedsOfTheThreeKinematics) {
  // 1000 rpm on a 5 mm radius: 104.72 rad/s, 0.5236 m/s.
  EXPECT_NEAR(rpm_to_surface_speed(1000.0, 5e-3), 1000.0 * 2.0 * std::numbers::pi / 60.0 * 5e-3,
              1e-15);
  EXPECT_DOUBLE_EQ(rotation_surface_speed(100.0, 5e-3), 0.5);
  EXPECT_DOUBLE_EQ(transverse_surface_speed(1000.0, 50e-6), 2.0 * std::numbers::pi * 0.05);
  // Angular oscillation equals transverse oscillation of the arc amplitude.
  EXPECT_DOUBLE_EQ(angular_oscillation_surface_speed(477.0, kDegree, 5e-3),
                   transverse_surface_speed(477.0, arc_length_amplitude(kDegree, 5e-3)));
}

TEST(Equivalence, InversesRoundTrip) {
  EXPECT_NEAR(surface_speed_to_rpm(rpm_to_surface_speed(750.0, 5e-3), 5e-3), 750.0, 1e-10);
  EXPECT_NEAR(transverse_frequency_for_surface_speed(transverse_surface_speed(955.0, 87e-6), 87e-6),
              955.0, 1e-10);
  EXPECT_NEAR(angular_oscillation_frequency_for_surface_speed(
                  angular_oscillation_surface_speed(239.0, kDegree, 5e-3), kDegree, 5e-3),
              239.0, 1e-10);
}

TEST(Equivalence, ZeroAmplitudeOrRadiusIsAClearError) {
  EXPECT_THROW(transverse_frequency_for_surface_speed(0.5, 0.0), Error);
  EXPECT_THROW(surface_speed_to_rpm(0.5, 0.0), Error);
  EXPECT_THROW(angular_oscillation_frequency_for_surface_speed(0.5, kDegree, -1.0), Error);
}

}  // namespace
}  // namespace spreadsim::motion
