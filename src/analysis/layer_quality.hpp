#pragma once
// Everything spreadsim reports about one layer: the packing-fraction field on bins and the
// simulated X-ray effective-depth map with its statistics (coverage, CDF, directional PSD).
#include <optional>
#include <vector>

#include "analysis/effective_depth.hpp"
#include "analysis/map_statistics.hpp"
#include "analysis/packing_field.hpp"

namespace spreadsim::analysis {

struct LayerAnalysisSettings {
  LayerWindow window;
  PackingFieldSettings packing;
  double pixel_m = 10e-6;                    // effective-depth pixels
  std::optional<double> layer_thickness_m;   // packing map = depth / thickness; default: mean layer height
  double coverage_threshold_m = 10e-6;
  double sector_half_angle_deg = 15.0;
  double band_min_per_m = 1e3, band_max_per_m = 1e4;  // 1-10 per mm
  bool hann_window = false;
};

struct LayerQuality {
  PackingField field;
  Map2D effective_depth;     // [m]
  Map2D top_surface;         // [m] above the substrate
  Map2D packing_map;         // depth / thickness
  double layer_thickness_m = 0.0;
  CoverageStatistics depth_statistics;
  Distribution depth_distribution;
  RadialSpectrum depth_spectrum;
  double peak_wavelength_total_m = 0.0, peak_wavelength_spreading_m = 0.0,
         peak_wavelength_transverse_m = 0.0;  // NaN when the band holds no power
};

LayerQuality analyse_layer(const std::vector<Sphere>& spheres, const LayerAnalysisSettings& settings);

}  // namespace spreadsim::analysis
