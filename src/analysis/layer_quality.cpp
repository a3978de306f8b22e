#include "analysis/layer_quality.hpp"

namespace spreadsim::analysis {

LayerQuality analyse_layer(const std::vector<Sphere>& spheres, const LayerAnalysisSettings& s) {
  LayerQuality q;
  q.field = compute_packing_field(spheres, s.window, s.packing);
  q.effective_depth = effective_depth_map(spheres, s.window, s.pixel_m);
  q.layer_thickness_m = s.layer_thickness_m.value_or(q.field.mean_layer_height_m);
  q.top_surface = top_surface_map(spheres, s.window, s.pixel_m);
  if (q.layer_thickness_m > 0.0) {
    q.packing_map = packing_map(q.effective_depth, q.layer_thickness_m);
  } else {  // a bare window: no layer to divide by
    q.packing_map = q.effective_depth;
  }
  q.depth_statistics = coverage_statistics(q.effective_depth, s.coverage_threshold_m);
  q.depth_distribution = value_distribution(q.effective_depth);
  q.depth_spectrum = radial_spectrum(power_spectrum(q.effective_depth, s.hann_window),
                                     s.sector_half_angle_deg);
  const auto peak = [&](const std::vector<double>& density) {
    return peak_wavelength(q.depth_spectrum, density, s.band_min_per_m, s.band_max_per_m);
  };
  q.peak_wavelength_total_m = peak(q.depth_spectrum.total);
  q.peak_wavelength_spreading_m = peak(q.depth_spectrum.spreading);
  q.peak_wavelength_transverse_m = peak(q.depth_spectrum.transverse);
  return q;
}

}  // namespace spreadsim::analysis
