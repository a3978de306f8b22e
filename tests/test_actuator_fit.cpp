// Four-parameter sine fits (IEEE 1057 style) of synthetic encoder traces as the testbed records
// them (paper.tex: 8 kSa/s, 1.25 um encoder, 100-1300 Hz): recovery of frequency and amplitude,
// honest uncertainties, clear errors, trace files and the batch validation table.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "actuator/batch_fit.hpp"
#include "actuator/sampling.hpp"
#include "core/error.hpp"
#include "scratch_folder.hpp"

namespace spreadsim::actuator {
namespace {

const EncoderModel kTestbedEncoder{8000.0, 1.25e-6, 0.5e-6, 1};

TEST(ActuatorFit, ExactSineIsRecoveredToRoundingError) {
  const SineWave wave{433.3, 25e-6, -2.0, 3e-6};
  const Trace trace = sample_sine(wave, {8000.0, 0.0, 0.0, 1}, 0.05);
  const SineFit fit = fit_sine(trace);
  EXPECT_NEAR(fit.frequency_hz, 433.3, 1e-7);
  EXPECT_NEAR(fit.amplitude_m, 25e-6, 1e-14);
  EXPECT_NEAR(fit.phase_rad, -2.0, 1e-7);
  EXPECT_NEAR(fit.offset_m, 3e-6, 1e-14);
  EXPECT_LT(fit.residual_rms_m, 1e-15);
  EXPECT_EQ(fit.samples, 400u);
  EXPECT_NEAR(fit.start_frequency_hz, 433.3, 8000.0 / 400.0);  // within a bin
}

TEST(ActuatorFit, QuantisedNoisyTracesFrom100To1300HzRecoverFrequencyAndAmplitude) {
  unsigned seed = 10;
  for (double f : {100.0, 237.0, 400.0, 555.5, 700.0, 850.0, 1000.0, 1111.0, 1300.0}) {
    for (double amplitude_m : {10e-6, 25e-6, 50e-6}) {
      EncoderModel encoder = kTestbedEncoder;
      encoder.seed = ++seed;
      const SineWave wave{f, amplitude_m, 0.1 * seed, -4e-6};
      const SineFit fit = fit_sine(sample_sine(wave, encoder, 0.05));
      EXPECT_NEAR(fit.frequency_hz / f, 1.0, 1e-3) << f << " Hz, " << amplitude_m;
      EXPECT_NEAR(fit.amplitude_m / amplitude_m, 1.0, 0.02) << f << " Hz, " << amplitude_m;
      // Noise 0.5 um plus rounding (1.25 um / sqrt(12)): about 0.6 um.
      EXPECT_NEAR(fit.residual_rms_m, 0.6e-6, 0.15e-6) << f << " Hz, " << amplitude_m;
    }
  }
}

TEST(ActuatorFit, QuantisedTracesWithoutNoiseRecoverFrequencyAndAmplitude) {
  for (double f : {100.0, 237.0, 400.0, 555.5, 700.0, 850.0, 1000.0, 1111.0, 1300.0}) {
    for (double amplitude_m : {10e-6, 25e-6, 50e-6}) {
      const SineWave wave{f, amplitude_m, 0.7, 0.0};
      const SineFit fit = fit_sine(sample_sine(wave, {8000.0, 1.25e-6, 0.0, 1}, 0.05));
      EXPECT_NEAR(fit.frequency_hz / f, 1.0, 1e-3) << f << " Hz, " << amplitude_m;
      EXPECT_NEAR(fit.amplitude_m / amplitude_m, 1.0, 0.02) << f << " Hz, " << amplitude_m;
    }
  }
}

// Root mean square of the errors over noise seeds against the mean reported standard deviation.
struct Scatter {
  double squared_error = 0.0, reported = 0.0;
  int count = 0;
  void add(double error, double reported_std) {
    squared_error += error * error, reported += reported_std, ++count;
  }
  double ratio() const { return std::sqrt(squared_error / count) / (reported / count); }
};

TEST(ActuatorFit, ReportedUncertaintiesMatchTheScatterOverNoiseSeeds) {
  const SineWave wave{777.0, 20e-6, 1.0, 0.0};
  Scatter frequency, amplitude, phase;
  for (unsigned seed = 100; seed < 140; ++seed) {
    const SineFit fit = fit_sine(sample_sine(wave, {8000.0, 0.0, 1e-6, seed}, 0.05));
    frequency.add(fit.frequency_hz - 777.0, fit.frequency_std_hz);
    amplitude.add(fit.amplitude_m - 20e-6, fit.amplitude_std_m);
    phase.add(std::remainder(fit.phase_rad - 1.0, 2.0 * std::numbers::pi), fit.phase_std_rad);
  }
  for (const Scatter* s : {&frequency, &amplitude, &phase}) {
    EXPECT_GT(s->ratio(), 0.6);
    EXPECT_LT(s->ratio(), 1.5);
  }
  // Cramer-Rao for a sine in white noise: std(A) = sigma sqrt(2/N) for N = 400.
  EXPECT_NEAR(amplitude.reported / amplitude.count, 1e-6 * std::sqrt(2.0 / 400.0),
              0.1e-6 * std::sqrt(2.0 / 400.0));
}

TEST(ActuatorFit, ShortOrFlatTracesAreClearErrors) {
  EXPECT_THROW(fit_sine(sample_sine({1000.0, 25e-6}, kTestbedEncoder, 0.0005)),
               Error);  // 4 samples
  try {
    fit_sine(sample_sine({100.0, 25e-6}, {8000.0, 0.0, 0.0, 1}, 0.012));  // 1.2 periods
    ADD_FAILURE() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("fewer than two periods"), std::string::npos) << e.what();
  }
}

class ActuatorTraceFiles : public test::ScratchFolderTest {};

TEST_F(ActuatorTraceFiles, TraceRoundTripsAndBadFilesNameTheLine) {
  const Trace trace = sample_sine({300.0, 25e-6}, kTestbedEncoder, 0.01);
  write_trace(dir_ / "trace.csv", trace);
  const Trace back = read_trace(dir_ / "trace.csv");
  ASSERT_EQ(back.time_s.size(), trace.time_s.size());
  EXPECT_NEAR(back.position_m[7], trace.position_m[7], 1e-14);
  auto message = [&](const std::string& text) {
    try {
      read_trace(write("bad.csv", text));
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("time_s,position_um\n0,1\n0.001,x\n").find("bad.csv:3: column 'position_um'"),
            std::string::npos);
  EXPECT_NE(message("# remark\ntime_s,position_um\n0,1\n0.001,1\n0.0005,1\n0.003,1\n")
                .find("bad.csv:5: time_s must increase"),
            std::string::npos);
  EXPECT_NE(message("time_s,pos\n0,1\n0.001,2\n").find("missing column 'position_um'"),
            std::string::npos);
  EXPECT_NE(message("time_s,position_um\n0,1\n0.001,2\n0.005,2\n").find("steady rate"),
            std::string::npos);
}

TEST_F(ActuatorTraceFiles, BatchTableComparesFitsWithTargets) {
  // Targets of 50 um reached as 34 um and 12 um, as in the study's validation table.
  write_trace(dir_ / "f506.csv", sample_sine({506.0, 34e-6}, kTestbedEncoder, 0.05));
  write_trace(dir_ / "f1071.csv", sample_sine({1071.0, 12e-6}, kTestbedEncoder, 0.05));
  write_trace(dir_ / "untargeted.csv", sample_sine({640.0, 20e-6}, kTestbedEncoder, 0.05));
  write("targets.csv", "trace,f_target_hz,a_target_um\nf506.csv,500,50\nf1071.csv,1050,50\n");
  const auto rows = fit_folder(dir_);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].trace, "f1071.csv");  // name order
  EXPECT_NEAR(error_pct(rows[0].fit.frequency_hz, *rows[0].target_frequency_hz), 2.0, 0.01);
  EXPECT_NEAR(error_pct(rows[0].fit.amplitude_m, *rows[0].target_amplitude_m), 76.0, 0.5);
  EXPECT_NEAR(error_pct(rows[1].fit.frequency_hz, *rows[1].target_frequency_hz), 1.2, 0.01);
  EXPECT_NEAR(error_pct(rows[1].fit.amplitude_m, *rows[1].target_amplitude_m), 32.0, 0.5);
  EXPECT_FALSE(rows[2].target_frequency_hz);
  write("targets.csv", "trace,f_target_hz,a_target_um\nmissing.csv,500,50\n");
  EXPECT_THROW(fit_folder(dir_), Error);
}

}  // namespace
}  // namespace spreadsim::actuator
