#pragma once
// The X-ray images a particle state would give, as `spreadsim xray simulate` and the Python
// module make them: the exact chord map over a window, then the detector (xray::
// simulate_exposures), and the record of what made them.
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/layer_window.hpp"
#include "analysis/map2d.hpp"
#include "analysis/sphere.hpp"
#include "process/xray_conversion.hpp"
#include "xray/simulated_exposures.hpp"

namespace spreadsim::process {

struct XraySimulationRequest {
  std::vector<double> window_mm;  // x0, x1, y0, y1; x becomes image x
  double substrate_z_mm = 0.0;
  double periodic_width_mm = 0.0;  // > 0: y is periodic, spheres on the seam count on both sides
  double pixel_um = 10.0;
  XrayConversionRequest conversion;
  xray::DetectorSettings detector;
};

struct XraySimulation {
  xray::SimulatedExposures images;
  analysis::Map2D effective_depth;  // the chord map the images were made from [m]
  nlohmann::json record;            // simulate.json, but for the state and the sample format
};

// The window, refused when bad or when its grid of pixels passes the limit: checked before a
// state is read or anything allocated.
analysis::LayerWindow checked_window(const XraySimulationRequest& request);

// Throws where checked_window does, or for a conversion it cannot resolve (naming
// `command_name` as resolve_conversion does).
XraySimulation simulate_xray_images(const std::vector<analysis::Sphere>& spheres,
                                    const XraySimulationRequest& request,
                                    const std::string& command_name);

}  // namespace spreadsim::process
