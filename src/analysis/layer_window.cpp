#include "analysis/layer_window.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "core/format.hpp"

namespace spreadsim::analysis {

LayerWindow layer_window(const std::vector<double>& mm, double substrate_z_mm,
                         double periodic_width_mm) {
  if (mm.size() != 4)
    throw Error("--window-mm: expected 4 values x0,x1,y0,y1, got " + std::to_string(mm.size()));
  const LayerWindow w{mm[0] * 1e-3, mm[1] * 1e-3,          mm[2] * 1e-3,
                      mm[3] * 1e-3, substrate_z_mm * 1e-3, periodic_width_mm * 1e-3};
  if (!(w.x1 > w.x0) || !(w.y1 > w.y0))
    throw Error("--window-mm: expected x0,x1,y0,y1 with x1 > x0 and y1 > y0");
  return w;
}

void require_particles_in(const std::vector<Sphere>& spheres, const LayerWindow& w,
                          const std::string& state) {
  double x_min = 1e300, x_max = -1e300, y_min = 1e300, y_max = -1e300;
  for (const auto& s : with_periodic_images(spheres, w)) {
    const Vec3& c = s.centre;
    if (c.x >= w.x0 && c.x < w.x1 && c.y >= w.y0 && c.y < w.y1) return;
    x_min = std::min(x_min, c.x);
    x_max = std::max(x_max, c.x);
    y_min = std::min(y_min, c.y);
    y_max = std::max(y_max, c.y);
  }
  throw Error("--window-mm " + format_number(w.x0 * 1e3) + "," + format_number(w.x1 * 1e3) + "," +
              format_number(w.y0 * 1e3) + "," + format_number(w.y1 * 1e3) +
              ": no particle centre of " + state + " lies in it" +
              (spheres.empty()
                   ? std::string(" (the state holds no particles)")
                   : " (the particles span x " + format_number(x_min * 1e3) + " to " +
                         format_number(x_max * 1e3) + " mm, y " + format_number(y_min * 1e3) +
                         " to " + format_number(y_max * 1e3) + " mm)"));
}

}  // namespace spreadsim::analysis
