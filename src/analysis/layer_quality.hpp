#pragma once
// Everything spreadsim reports about one layer: the packing-fraction field on bins and the
// simulated X-ray effective-depth map with its statistics (coverage, CDF, directional PSD).
#include <optional>
#include <vector>

#include "analysis/effective_depth.hpp"
#include "analysis/map_statistics.hpp"
#include "analysis/packing_field.hpp"

namespace spreadsim::analysis {

// The statistics settings (coverage threshold, PSD sectors and band) apply to the depth map.
struct LayerAnalysisSettings : MapStatisticsSettings {
  LayerWindow window;
  PackingFieldSettings packing;
  double pixel_m = 10e-6;  // effective-depth pixels
  std::optional<double>
      layer_thickness_m;  // packing map = depth / thickness; default: mean layer height
};

struct LayerQuality {
  PackingField field;
  Map2D effective_depth;  // [m]
  Map2D top_surface;      // [m] above the substrate
  Map2D packing_map;      // depth / thickness
  double layer_thickness_m = 0.0;
  MapSummary depth;  // statistics of effective_depth
};

LayerQuality analyse_layer(const std::vector<Sphere>& spheres,
                           const LayerAnalysisSettings& settings);

}  // namespace spreadsim::analysis
