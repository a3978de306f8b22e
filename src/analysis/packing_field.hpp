#pragma once
// The packing-fraction field of a spread layer (paper.tex, "Quality metric"; Meier et al. 2019):
// bins over the evaluation window, bin height = highest particle top of the particles whose centre
// lies in the bin, mean layer height = mean bin height, packing fraction of a bin = particle volume
// in the bin column below the mean layer height (integrated on voxels) / (bin area x mean height).
#include <vector>

#include "analysis/map2d.hpp"
#include "analysis/sphere.hpp"

namespace spreadsim::analysis {

struct PackingFieldSettings {
  double bin_m = 100e-6;
  double voxel_m = 2.5e-6;
};

struct PackingField {
  Map2D bin_height;        // [m] above the substrate; 0 for an empty bin
  Map2D packing_fraction;  // [-]
  double mean_layer_height_m = 0.0;
  double mean = 0.0, std = 0.0, min = 0.0, max = 0.0;  // of the packing fraction over bins
};

// Throws spreadsim::Error for an empty or inverted window or non-positive sizes.
PackingField compute_packing_field(const std::vector<Sphere>& spheres, const LayerWindow& window,
                                   const PackingFieldSettings& settings = {});

// Bins that fit the window: the count nearest to length / requested size (at least one).
std::size_t bin_count(double length, double requested_size);

}  // namespace spreadsim::analysis
