#pragma once
// The force a feedforward controller commands to oscillate the roller by
// x = A sin(2 pi f (t - t0) + phi): the oscillator's own force m x'' + b x' + k_T x
// (actuator/oscillator.hpp). Where that needs more than the voice coil's force limit, the
// commanded sine is scaled down to the limit, so that the oscillator alone settles at the
// amplitude the actuator model calls reachable. Nothing is fed back: what the powder's load takes
// off the amplitude shows in the motion (dem/driven_axis.hpp integrates it).
#include <limits>

#include "actuator/oscillator.hpp"
#include "actuator/sampling.hpp"

namespace spreadsim::actuator {

struct FeedforwardDrive {
  Oscillator oscillator;
  SineWave target;  // offset unused
  double start_s = 0.0;
  double end_s = std::numeric_limits<double>::infinity();  // the drive stops: no force after it
  double force_limit_n = 0.0;

  // The amplitude the commanded force sustains: the target's, or less at the force limit (or the
  // oscillator's amplitude limit).
  double commanded_amplitude_m() const;
  double force_amplitude_n() const;  // of the commanded force
  // Where the target puts the roller at time t (0 before the start).
  double target_m(double time_s) const;
  // The force at time t (0 outside [start, end)).
  double force_n(double time_s) const;
};

// The steady amplitude of the oscillator alone under the drive's force sampled every
// `sample_period_s` and held (0: continuous): a held sine's fundamental is the sine scaled by
// sin(x)/x, x = pi f T, and half a sample late (its harmonics lie near the sample rate, far above
// the oscillator's resonance).
double free_amplitude_m(const FeedforwardDrive& drive, double sample_period_s);

}  // namespace spreadsim::actuator
