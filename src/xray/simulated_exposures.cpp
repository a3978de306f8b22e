#include "xray/simulated_exposures.hpp"

#include <algorithm>
#include <random>

#include "core/error.hpp"
#include "xray/transmission.hpp"

namespace spreadsim::xray {
namespace {

class Detector {
 public:
  explicit Detector(const DetectorSettings& s)
      : s_(s), rng_(s.seed), read_(0.0, s.read_noise_counts) {}

  // One pixel's reading for a mean signal (above dark) of `signal` counts.
  double read(double signal) {
    if (s_.photon_noise && signal > 0.0)
      signal = static_cast<double>(std::poisson_distribution<long>(signal)(rng_));
    const double noise = s_.read_noise_counts > 0.0 ? read_(rng_) : 0.0;
    return std::max(0.0, s_.dark_counts + signal + noise);
  }
  Image expose(const Image& transmission) {
    Image out = transmission;
    for (double& v : out.values) v = read(s_.bare_counts * v);
    return out;
  }

 private:
  DetectorSettings s_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> read_;
};

}  // namespace

SimulatedExposures simulate_exposures(const analysis::Map2D& effective_depth,
                                      const DepthConversion& conversion,
                                      const DetectorSettings& d) {
  if (!(d.bare_counts > 0.0) || !(d.dark_counts >= 0.0) || !(d.read_noise_counts >= 0.0))
    throw Error("detector: bare counts must be positive, dark counts and read noise not negative");
  analysis::Map2D transmission = effective_depth;
  for (double& v : transmission.values) v = conversion.transmission(v);
  const Image t = to_image(transmission);
  Detector detector(d);
  SimulatedExposures out;
  out.powder = detector.expose(t);
  out.bare = detector.expose(Image(t.width, t.height, 1.0));
  out.dark = detector.expose(Image(t.width, t.height, 0.0));
  return out;
}

}  // namespace spreadsim::xray
