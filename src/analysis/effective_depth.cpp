#include "analysis/effective_depth.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/packing_field.hpp"
#include "core/error.hpp"

namespace spreadsim::analysis {
namespace {

Map2D empty_map(const LayerWindow& w, double pixel_m) {
  if (!(w.x1 > w.x0) || !(w.y1 > w.y0)) throw Error("evaluation window is empty or inverted");
  if (!(pixel_m > 0.0)) throw Error("pixel size must be positive");
  const std::size_t nx = bin_count(w.length(), pixel_m), ny = bin_count(w.width(), pixel_m);
  return Map2D(nx, ny, w.length() / static_cast<double>(nx), w.width() / static_cast<double>(ny),
               w.x0, w.y0);
}

// Calls visit(value, half_chord, sphere) for every pixel whose centre lies under a sphere
// (periodic images included); half_chord = sqrt(R^2 - rho^2) at the pixel centre.
template <typename Visit>
void for_each_covered_pixel(const std::vector<Sphere>& spheres, const LayerWindow& w, Map2D& map,
                            Visit visit) {
  const auto first = [](double lo, double origin, double step) {
    return std::max(0L, static_cast<long>(std::ceil((lo - origin) / step - 0.5)));
  };
  const auto last = [](double hi, double origin, double step, std::size_t n) {
    return std::min(static_cast<long>(n) - 1,
                    static_cast<long>(std::floor((hi - origin) / step - 0.5)));
  };
  for (const Sphere& s : with_periodic_images(spheres, w)) {
    const double r = s.radius;
    const long ix1 = last(s.centre.x + r, map.origin_x_m, map.pixel_x_m, map.nx);
    const long iy1 = last(s.centre.y + r, map.origin_y_m, map.pixel_y_m, map.ny);
    for (long iy = first(s.centre.y - r, map.origin_y_m, map.pixel_y_m); iy <= iy1; ++iy)
      for (long ix = first(s.centre.x - r, map.origin_x_m, map.pixel_x_m); ix <= ix1; ++ix) {
        const auto px = static_cast<std::size_t>(ix), py = static_cast<std::size_t>(iy);
        const double dx = map.centre_x(px) - s.centre.x, dy = map.centre_y(py) - s.centre.y;
        const double h2 = r * r - dx * dx - dy * dy;
        if (h2 > 0.0) visit(map.at(px, py), std::sqrt(h2), s);
      }
  }
}

}  // namespace

Map2D effective_depth_map(const std::vector<Sphere>& spheres, const LayerWindow& w,
                          double pixel_m) {
  Map2D depth = empty_map(w, pixel_m);
  for_each_covered_pixel(spheres, w, depth, [](double& value, double half_chord, const Sphere&) {
    value += 2.0 * half_chord;
  });
  return depth;
}

Map2D top_surface_map(const std::vector<Sphere>& spheres, const LayerWindow& w, double pixel_m) {
  Map2D top = empty_map(w, pixel_m);
  for_each_covered_pixel(spheres, w, top, [&](double& value, double half_chord, const Sphere& s) {
    value = std::max(value, s.centre.z + half_chord - w.substrate_z);
  });
  return top;
}

Map2D packing_map(const Map2D& effective_depth, double layer_thickness_m) {
  if (!(layer_thickness_m > 0.0)) throw Error("layer thickness must be positive");
  Map2D packing = effective_depth;
  for (double& v : packing.values) v /= layer_thickness_m;
  return packing;
}

}  // namespace spreadsim::analysis
