#include "dem/body_surface.hpp"

#include <cmath>

namespace spreadsim::dem {

std::optional<SurfaceContact> surface_contact(const geometry::MeshIndex& mesh, const Vec3& centre, double reach) {
  if (norm_squared(centre - mesh.centre()) > std::pow(mesh.radius() + reach, 2)) return std::nullopt;
  const auto hit = mesh.closest(centre, reach);
  if (!hit) return std::nullopt;
  // A centre behind a face has gone through it: push it back out along the face normal.
  const Vec3& face_normal = mesh.normal(hit->triangle);
  const bool behind = hit->feature == geometry::Feature::face && dot(centre - hit->point, face_normal) < 0.0;
  const Vec3 normal = (behind || hit->distance == 0.0) ? -face_normal : (1.0 / hit->distance) * (hit->point - centre);
  return SurfaceContact{hit->point, normal, behind ? -hit->distance : hit->distance};
}

std::optional<SurfaceContact> surface_contact(const geometry::Cylinder& cylinder, const Vec3& centre, double reach) {
  const Vec3 radial{centre.x, 0.0, centre.z};
  const double from_axis = norm(radial);
  const double distance = from_axis - cylinder.radius;
  if (distance > reach || from_axis == 0.0) return std::nullopt;
  const Vec3 outward = (1.0 / from_axis) * radial;
  return SurfaceContact{Vec3{0.0, centre.y, 0.0} + cylinder.radius * outward, -outward, distance};
}

}  // namespace spreadsim::dem
