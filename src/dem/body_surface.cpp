#include "dem/body_surface.hpp"

#include <algorithm>
#include <cmath>

namespace spreadsim::dem {

std::optional<SurfaceContact> surface_contact(const geometry::MeshIndex& mesh, const Vec3& centre,
                                              double reach) {
  // Behind the surface, look as deep as the index answers: a centre squeezed through a tool
  // deeper than its contact reach must still be pushed back, or it crosses the tool unseen.
  const double depth = mesh.query_radius();
  if (norm_squared(centre - mesh.centre()) > std::pow(mesh.radius() + std::max(reach, depth), 2))
    return std::nullopt;
  const auto hit = mesh.closest(centre, depth);
  if (!hit) return std::nullopt;
  // The pseudo-normal tells the side on edges and corners as the face normal does on faces.
  const bool behind = dot(centre - hit->point, hit->outward) < 0.0;
  if (!behind && hit->distance > reach) return std::nullopt;
  const Vec3 normal = behind                 ? -hit->outward
                      : hit->distance == 0.0 ? -mesh.normal(hit->triangle)
                                             : (1.0 / hit->distance) * (hit->point - centre);
  return SurfaceContact{hit->point, normal, behind ? -hit->distance : hit->distance};
}

std::optional<SurfaceContact> surface_contact(const geometry::Cylinder& cylinder,
                                              const Vec3& centre, double reach) {
  const Vec3 radial{centre.x, 0.0, centre.z};
  const double from_axis = norm(radial);
  const double distance = from_axis - cylinder.radius;
  if (distance > reach || from_axis == 0.0) return std::nullopt;
  const Vec3 outward = (1.0 / from_axis) * radial;
  return SurfaceContact{Vec3{0.0, centre.y, 0.0} + cylinder.radius * outward, -outward, distance};
}

}  // namespace spreadsim::dem
