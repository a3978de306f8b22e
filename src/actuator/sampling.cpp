#include "actuator/sampling.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include "core/error.hpp"
#include "core/format.hpp"

namespace spreadsim::actuator {
namespace {

constexpr double kPi = std::numbers::pi;

void check_sampling(double frequency_hz, double rate_sa_s) {
  if (!(frequency_hz > 0.0))
    throw Error("frequency must be positive, got " + format_number(frequency_hz, "Hz"));
  if (!(rate_sa_s > 2.0 * frequency_hz))
    throw Error("sample rate " + format_number(rate_sa_s, "Sa/s") +
                " must exceed twice the frequency (Nyquist), 2 x " +
                format_number(frequency_hz, "Hz"));
}

}  // namespace

double SineWave::position_m(double time_s) const {
  return offset_m + amplitude_m * std::sin(2.0 * kPi * frequency_hz * time_s + phase_rad);
}

SamplingErrors sampling_errors(double frequency_hz, double rate_sa_s, double amplitude_m,
                               double resolution_m) {
  check_sampling(frequency_hz, rate_sa_s);
  if (!(amplitude_m > 0.0)) throw Error("amplitude must be positive");
  if (!(resolution_m >= 0.0)) throw Error("encoder resolution must not be negative");
  // Over one sample interval the phase advances by phi = 2 pi f / fs. Held value: sin(a + u) -
  // sin(a) = 2 cos(a + u/2) sin(u/2) peaks at 2 sin(phi/2) as u -> phi. Chord: the sag is largest
  // for an interval centred on a crest, 1 - cos(phi/2) (tests check both against brute force).
  const double half_step_rad = kPi * frequency_hz / rate_sa_s;
  SamplingErrors e;
  e.samples_per_period = rate_sa_s / frequency_hz;
  e.zero_order_hold_worst_m = 2.0 * amplitude_m * std::sin(half_step_rad);
  e.linear_interpolation_worst_m = amplitude_m * (1.0 - std::cos(half_step_rad));
  e.zero_order_hold_lag_deg = half_step_rad * 180.0 / kPi;
  e.quantisation_worst_m = 0.5 * resolution_m;
  return e;
}

double quantise(double position_m, double resolution_m) {
  return resolution_m > 0.0 ? resolution_m * std::round(position_m / resolution_m) : position_m;
}

Trace sample_sine(const SineWave& wave, const EncoderModel& encoder, double duration_s) {
  check_sampling(wave.frequency_hz, encoder.rate_sa_s);
  if (!(duration_s > 0.0)) throw Error("duration must be positive");
  if (!(encoder.noise_m >= 0.0)) throw Error("noise must not be negative");
  std::mt19937_64 rng(encoder.seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  Trace trace;
  for (std::size_t k = 0;; ++k) {
    const double t = static_cast<double>(k) / encoder.rate_sa_s;
    if (t >= duration_s) break;
    const double measured = wave.position_m(t) + encoder.noise_m * noise(rng);
    trace.time_s.push_back(t);
    trace.position_m.push_back(quantise(measured, encoder.resolution_m));
  }
  return trace;
}

}  // namespace spreadsim::actuator
