// Controller sampling of a sine (paper.tex: 8 kSa/s feedback, 1.25 um encoder, the figure of a
// 1 kHz sine discretised): samples per period, the worst error of a zero-order hold and of linear
// interpolation against brute force, encoder rounding, synthetic traces.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "actuator/sampling.hpp"
#include "core/error.hpp"

namespace spreadsim::actuator {
namespace {

constexpr double kPi = std::numbers::pi;

// Largest |sine - reconstruction| over many phases and every instant of one sample interval.
struct BruteForceErrors {
  double hold = 0.0, linear = 0.0;
};
BruteForceErrors brute_force(double frequency_hz, double rate_sa_s, double amplitude_m) {
  const double step_rad = 2.0 * kPi * frequency_hz / rate_sa_s;
  BruteForceErrors e;
  for (int p = 0; p < 720; ++p) {
    const double start = 2.0 * kPi * p / 720.0;
    const double first = amplitude_m * std::sin(start),
                 next = amplitude_m * std::sin(start + step_rad);
    for (int k = 0; k <= 400; ++k) {
      const double u = k / 400.0, x = amplitude_m * std::sin(start + u * step_rad);
      e.hold = std::max(e.hold, std::abs(x - first));
      e.linear = std::max(e.linear, std::abs(x - (first + u * (next - first))));
    }
  }
  return e;
}

TEST(ActuatorSampling, OneKilohertzAtEightKilosamplesPerSecond) {
  const auto e = sampling_errors(1000.0, 8000.0, 25e-6, 1.25e-6);
  EXPECT_DOUBLE_EQ(e.samples_per_period, 8.0);
  EXPECT_NEAR(e.zero_order_hold_worst_m, 50e-6 * std::sin(kPi / 8.0), 1e-15);  // 19.13 um
  EXPECT_NEAR(e.zero_order_hold_worst_m, 19.134e-6, 1e-9);
  EXPECT_NEAR(e.linear_interpolation_worst_m, 25e-6 * (1.0 - std::cos(kPi / 8.0)),
              1e-15);  // 1.90 um
  EXPECT_NEAR(e.linear_interpolation_worst_m, 1.903e-6, 1e-9);
  EXPECT_DOUBLE_EQ(e.zero_order_hold_lag_deg, 22.5);
  EXPECT_DOUBLE_EQ(e.quantisation_worst_m, 0.625e-6);
}

TEST(ActuatorSampling, WorstErrorsMatchBruteForceFromSlowToNearNyquist) {
  for (double f : {100.0, 700.0, 1300.0, 2500.0, 3900.0}) {
    const auto e = sampling_errors(f, 8000.0, 25e-6, 0.0);
    const auto b = brute_force(f, 8000.0, 25e-6);
    // The brute force samples instants and phases, so it approaches the supremum from below.
    EXPECT_NEAR(e.zero_order_hold_worst_m, b.hold, 2e-3 * e.zero_order_hold_worst_m) << f;
    EXPECT_GE(e.zero_order_hold_worst_m, b.hold * (1.0 - 1e-12)) << f;
    EXPECT_NEAR(e.linear_interpolation_worst_m, b.linear, 2e-3 * e.linear_interpolation_worst_m)
        << f;
    EXPECT_GE(e.linear_interpolation_worst_m, b.linear * (1.0 - 1e-12)) << f;
  }
}

TEST(ActuatorSampling, BelowNyquistIsAClearError) {
  EXPECT_THROW(sampling_errors(4000.0, 8000.0, 25e-6, 0.0), Error);
  EXPECT_THROW(sample_sine({5000.0, 25e-6}, EncoderModel{}, 0.01), Error);
  try {
    sampling_errors(4000.0, 8000.0, 25e-6, 0.0);
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("Nyquist"), std::string::npos) << e.what();
  }
}

TEST(ActuatorSampling, EncoderRoundsToWholeCounts) {
  EXPECT_DOUBLE_EQ(quantise(3.1e-6, 1.25e-6), 2.5e-6);
  EXPECT_DOUBLE_EQ(quantise(3.2e-6, 1.25e-6), 3.75e-6);
  EXPECT_DOUBLE_EQ(quantise(-0.7e-6, 1.25e-6), -1.25e-6);
  EXPECT_DOUBLE_EQ(quantise(3.1e-6, 0.0), 3.1e-6);
}

TEST(ActuatorSampling, SyntheticTraceIsSampledRoundedAndRepeatable) {
  const SineWave wave{1000.0, 25e-6, 0.3, 2e-6};
  const EncoderModel encoder{8000.0, 1.25e-6, 0.0, 7};
  const Trace trace = sample_sine(wave, encoder, 0.01);
  ASSERT_EQ(trace.time_s.size(), 80u);
  for (std::size_t k = 0; k < trace.time_s.size(); ++k) {
    EXPECT_NEAR(trace.time_s[k], k / 8000.0, 1e-15);
    const double counts = trace.position_m[k] / 1.25e-6;
    EXPECT_NEAR(counts, std::round(counts), 1e-9);
    EXPECT_LE(std::abs(trace.position_m[k] - wave.position_m(trace.time_s[k])), 0.625e-6 + 1e-15);
  }
  const EncoderModel noisy{8000.0, 1.25e-6, 0.5e-6, 7};
  EXPECT_EQ(sample_sine(wave, noisy, 0.01).position_m, sample_sine(wave, noisy, 0.01).position_m);
  EXPECT_NE(sample_sine(wave, noisy, 0.01).position_m, trace.position_m);
}

}  // namespace
}  // namespace spreadsim::actuator
