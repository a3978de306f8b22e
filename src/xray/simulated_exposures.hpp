#pragma once
// The images a layer of known effective depth would give on the detector, so that a simulated
// layer goes through the very pipeline a measured one does: Beer-Lambert (or the calibration
// curve) over the depth map, a uniform beam, and optionally photon (Poisson) and read (Gaussian)
// noise.
#include <cstdint>

#include "analysis/map2d.hpp"
#include "xray/depth_conversion.hpp"
#include "xray/image.hpp"

namespace spreadsim::xray {

struct DetectorSettings {
  double bare_counts = 20000.0;    // mean signal of a bare-plate pixel above the dark level
  double dark_counts = 0.0;        // offset of every pixel, what a dark frame records
  bool photon_noise = false;       // signal counts drawn from a Poisson distribution
  double read_noise_counts = 0.0;  // standard deviation of Gaussian noise added to every frame
  std::uint64_t seed = 1;
};

struct SimulatedExposures {
  Image powder, bare, dark;  // spreading along image x (xray/transmission.hpp)
};

// Counts below zero (read noise on a small offset) read 0, as a detector's do. Throws for
// negative counts or noise in the settings.
SimulatedExposures simulate_exposures(const analysis::Map2D& effective_depth,
                                      const DepthConversion& conversion,
                                      const DetectorSettings& detector);

}  // namespace spreadsim::xray
