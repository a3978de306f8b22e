#pragma once
// The particle state the layer analysis needs: centres and radii, nothing of the engine.
#include <vector>

#include "core/vec3.hpp"

namespace spreadsim::analysis {

struct Sphere {
  Vec3 centre;
  double radius = 0.0;
};

// Where the layer is judged: the evaluation window over the substrate, and the period of the
// transverse (y) direction when it is periodic, so that spheres crossing y = W count on both sides.
struct LayerWindow {
  double x0 = 0.0, x1 = 0.0, y0 = 0.0, y1 = 0.0;  // [m]
  double substrate_z = 0.0;                       // [m]
  double periodic_width = 0.0;                    // [m]; 0: not periodic

  double length() const { return x1 - x0; }
  double width() const { return y1 - y0; }
};

// The sphere and, with a periodic width, its images at y - W and y + W.
std::vector<Sphere> with_periodic_images(const std::vector<Sphere>& spheres, const LayerWindow& w);

}  // namespace spreadsim::analysis
