#include "analysis/sphere.hpp"

namespace spreadsim::analysis {

std::vector<Sphere> with_periodic_images(const std::vector<Sphere>& spheres, const LayerWindow& w) {
  if (w.periodic_width <= 0.0) return spheres;
  std::vector<Sphere> all;
  all.reserve(spheres.size() * 3);
  for (const Sphere& s : spheres)
    for (const double shift : {-w.periodic_width, 0.0, w.periodic_width})
      all.push_back({{s.centre.x, s.centre.y + shift, s.centre.z}, s.radius});
  return all;
}

}  // namespace spreadsim::analysis
