#include "dem/body_candidates.hpp"

#include <cmath>

namespace spreadsim::dem {

double rotation_lever(const BodySurface& surface, const Vec3& axis) {
  if (const auto* mesh = std::get_if<std::shared_ptr<const geometry::MeshIndex>>(&surface))
    return norm((*mesh)->centre()) + (*mesh)->radius();
  // The cylinder's axis is the body frame's y axis: turning about it leaves the surface in place.
  const Vec3 off_axis = cross(axis, Vec3{0.0, 1.0, 0.0});
  return norm(off_axis) < 1e-12 ? 0.0 : std::numeric_limits<double>::infinity();
}

}  // namespace spreadsim::dem
