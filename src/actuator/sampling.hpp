#pragma once
// What the motor controller sees of a sine: samples at its rate (8 kSa/s in paper.tex), each
// rounded to the encoder's resolution (1.25 um), and how far a held or interpolated set-point
// strays from the continuous sine (paper.tex figure "exemplary discretization of a sine wave with
// 1 kHz frequency").
#include "actuator/trace.hpp"

namespace spreadsim::actuator {

struct SineWave {
  double frequency_hz = 0.0;
  double amplitude_m = 0.0;
  double phase_rad = 0.0;
  double offset_m = 0.0;
  double position_m(double time_s) const;
};

struct SamplingErrors {
  double samples_per_period = 0.0;
  // Worst distance of the sine from its last sample: 2 A sin(pi f / fs).
  double zero_order_hold_worst_m = 0.0;
  // Worst distance of the sine from the chord between two samples: A (1 - cos(pi f / fs)).
  double linear_interpolation_worst_m = 0.0;
  // A hold lags the sine by half a sample on average: 180 f / fs degrees.
  double zero_order_hold_lag_deg = 0.0;
  // Rounding to the encoder's resolution: half a count.
  double quantisation_worst_m = 0.0;
};

// Requires 0 < 2 f < fs (Nyquist), A > 0 and a resolution >= 0 (0: exact positions).
SamplingErrors sampling_errors(double frequency_hz, double rate_sa_s, double amplitude_m,
                               double resolution_m);

// Rounds to the nearest multiple of the resolution; a resolution of 0 keeps the value.
double quantise(double position_m, double resolution_m);

struct EncoderModel {
  double rate_sa_s = 8000.0;
  double resolution_m = 1.25e-6;
  double noise_m = 0.0;  // standard deviation of Gaussian noise added before rounding
  unsigned seed = 1;
};

// Samples at t = k / fs for t < duration_s, with noise and rounding; deterministic per seed.
Trace sample_sine(const SineWave& wave, const EncoderModel& encoder, double duration_s);

}  // namespace spreadsim::actuator
