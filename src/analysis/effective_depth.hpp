#pragma once
// Pixel maps seen from above: the simulated X-ray effective depth (per pixel, the summed chord
// length along z through all spheres at the pixel centre; exact chords, no voxels), which is what
// a transmission image measures, and the height of the top surface.
#include <vector>

#include "analysis/map2d.hpp"
#include "analysis/sphere.hpp"

namespace spreadsim::analysis {

// Both throw spreadsim::Error for an empty window or a non-positive pixel size.
Map2D effective_depth_map(const std::vector<Sphere>& spheres, const LayerWindow& window,
                          double pixel_m = 10e-6);
// Height of the highest sphere surface above the substrate at each pixel centre (0: bare).
Map2D top_surface_map(const std::vector<Sphere>& spheres, const LayerWindow& window,
                      double pixel_m = 10e-6);

// depth / layer thickness: the packing fraction each pixel column would have.
Map2D packing_map(const Map2D& effective_depth, double layer_thickness_m);

}  // namespace spreadsim::analysis
