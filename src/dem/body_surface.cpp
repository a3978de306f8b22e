#include "dem/body_surface.hpp"

#include <algorithm>
#include <cmath>

namespace spreadsim::dem {

std::optional<SurfaceContact> surface_contact(const geometry::Cylinder& cylinder,
                                              const Vec3& centre, double reach,
                                              geometry::FaceRegion*, double) {
  const Vec3 radial{centre.x, 0.0, centre.z};
  const double from_axis = norm(radial);
  const double distance = from_axis - cylinder.radius;
  if (distance > reach || from_axis == 0.0) return std::nullopt;
  const Vec3 outward = (1.0 / from_axis) * radial;
  return SurfaceContact{Vec3{0.0, centre.y, 0.0} + cylinder.radius * outward, -outward, distance};
}

}  // namespace spreadsim::dem
