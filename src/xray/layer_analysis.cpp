#include "xray/layer_analysis.hpp"

namespace spreadsim::xray {

analysis::Map2D effective_depth_map(const analysis::Map2D& transmission,
                                    const DepthConversion& conversion, std::size_t& extrapolated) {
  analysis::Map2D depth = transmission;
  extrapolated = 0;
  for (double& v : depth.values) {
    extrapolated += conversion.extrapolated(v);
    v = conversion.depth_m(v);
  }
  return depth;
}

XrayLayer analyse_xray_layer(const Exposures& exposures, const DepthConversion& conversion,
                             const XraySettings& s) {
  XrayLayer layer;
  const Transmission t = transmission(exposures, s.region, s.transmission_floor);
  layer.counts = t.counts;
  layer.transmission = to_map(t.image, s.pixel_m, s.spreading_axis);
  layer.effective_depth =
      effective_depth_map(layer.transmission, conversion, layer.extrapolated_pixels);
  layer.depth = analysis::summarise_map(layer.effective_depth, s);
  if (s.nominal_thickness_m > 0.0)
    layer.packing_fraction_mean = layer.depth.statistics.mean / s.nominal_thickness_m;
  return layer;
}

}  // namespace spreadsim::xray
