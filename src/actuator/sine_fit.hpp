#pragma once
// Four-parameter sine fit of a position trace, x(t) = A sin(2 pi f t + phi) + c, in the manner
// of IEEE Std 1057 (sections on the three- and four-parameter fits): for a trial frequency the
// amplitude, phase and offset follow from linear least squares, and an outer search over the
// frequency, started at the peak of the trace's spectrum, minimises the residual. This is how the
// study read frequency and amplitude off the voice-coil encoder (paper.tex, "encoder output and
// fitted sine curve").
#include "actuator/trace.hpp"

namespace spreadsim::actuator {

struct SineFit {
  double frequency_hz = 0.0;
  double amplitude_m = 0.0;
  double phase_rad = 0.0;  // at t = 0 of the trace's time axis, in (-pi, pi]
  double offset_m = 0.0;
  // One standard deviation each, from the covariance of the least-squares problem with the
  // residual variance as the noise estimate.
  double frequency_std_hz = 0.0;
  double amplitude_std_m = 0.0;
  double phase_std_rad = 0.0;
  double offset_std_m = 0.0;
  double residual_rms_m = 0.0;
  double start_frequency_hz = 0.0;  // the interpolated spectral peak the search began at
  std::size_t samples = 0;
  double position_m(double time_s) const;
};

// Needs at least 8 samples and two periods of the oscillation in the trace.
SineFit fit_sine(const Trace& trace);

// The three-parameter fit at a known frequency (amplitude, phase and offset; no uncertainties):
// a trace's component at that frequency, e.g. a load at the drive's. Needs at least 8 samples.
SineFit fit_sine_at(const Trace& trace, double frequency_hz);

}  // namespace spreadsim::actuator
