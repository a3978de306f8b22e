#pragma once
// The transversely oscillating roller as a driven spring-mass-damper (paper.tex, "Mechanized
// Spreading Testbed", eq. "voice coil forces"): for x = A sin(omega t) the voice coil supplies
// F = m x'' + b x' + k_T x, a sine of amplitude |F| = A sqrt((k_T - m omega^2)^2 + (b omega)^2).
// Springs that put the natural frequency near the target cancel most of the inertial force.
#include <limits>
#include <optional>

namespace spreadsim::actuator {

struct Oscillator {
  double moving_mass_kg = 0.0;  // m: roller, shaft, coil and spring seats
  double stiffness_n_m = 0.0;   // k_T: all springs acting on the roller
  double damping_n_s_m = 0.0;   // b: viscous equivalent of the friction in the guides
  // Largest amplitude the linear model holds for (a pre-loaded spring leaving its seat, the end
  // of the stroke); larger amplitudes are not reachable.
  double amplitude_limit_m = std::numeric_limits<double>::infinity();
};

// Frequencies [low, high] in Hz; low may be 0 (static).
struct FrequencyBand {
  double low_hz = 0.0;
  double high_hz = 0.0;
};

// Undamped natural frequency sqrt(k_T / m) / 2 pi.
double natural_frequency_hz(const Oscillator& oscillator);

// Amplitude of the voice-coil force for x = A sin(2 pi f t).
double force_amplitude_n(const Oscillator& oscillator, double frequency_hz, double amplitude_m);

// Frequency of least force per amplitude: omega^2 = k_T/m - b^2/(2 m^2) (0 when that is
// negative). Slightly below the natural frequency; equal to it without damping.
double minimum_force_frequency_hz(const Oscillator& oscillator);

// The largest amplitude that a force amplitude `force_limit_n` sustains at `frequency_hz`,
// capped at the oscillator's amplitude limit.
double reachable_amplitude_m(const Oscillator& oscillator, double frequency_hz,
                             double force_limit_n);

// The frequencies at which amplitude `amplitude_m` needs at most `force_limit_n`; none when the
// least force already exceeds the limit or the amplitude exceeds the amplitude limit.
std::optional<FrequencyBand> force_band(const Oscillator& oscillator, double amplitude_m,
                                        double force_limit_n);

}  // namespace spreadsim::actuator
