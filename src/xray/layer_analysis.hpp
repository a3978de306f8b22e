#pragma once
// A measured layer from its X-ray images: transmission, effective depth, and the same statistics
// as a simulated layer (analysis::summarise_map: coverage, CDF, directional PSD, peak wavelength).
#include <cstddef>
#include <optional>

#include "analysis/map_statistics.hpp"
#include "xray/depth_conversion.hpp"
#include "xray/transmission.hpp"

namespace spreadsim::xray {

struct XraySettings : analysis::MapStatisticsSettings {
  double pixel_m = 10e-6;
  double nominal_thickness_m = 0.0;  // > 0: packing fraction = mean effective depth / thickness
  std::optional<PixelRegion> region;
  SpreadingAxis spreading_axis = SpreadingAxis::image_x;
  double transmission_floor = 1e-3;  // T <= 0 is set to this (see TransmissionCounts)
};

struct XrayLayer {
  TransmissionCounts counts;
  std::size_t extrapolated_pixels = 0;  // deeper than the calibration curve reaches
  analysis::Map2D transmission;         // in the analysis orientation, like the depth
  analysis::Map2D effective_depth;      // [m]
  analysis::MapSummary depth;
  double packing_fraction_mean = 0.0;  // 0 without a nominal thickness
};

// Effective depth of every pixel of a transmission map, counting the extrapolated ones.
analysis::Map2D effective_depth_map(const analysis::Map2D& transmission,
                                    const DepthConversion& conversion, std::size_t& extrapolated);

XrayLayer analyse_xray_layer(const Exposures& exposures, const DepthConversion& conversion,
                             const XraySettings& settings);

}  // namespace spreadsim::xray
