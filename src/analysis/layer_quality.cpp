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
  q.depth = summarise_map(q.effective_depth, s);
  return q;
}

}  // namespace spreadsim::analysis
