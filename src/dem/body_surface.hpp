#pragma once
// The surface of a rigid body in its own frame, and the one contact a particle makes with it.
// A triangle mesh (STL parts, segmented rollers, walls) or an analytic cylinder.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <variant>

#include "geometry/cylinder.hpp"
#include "geometry/mesh_index.hpp"

namespace spreadsim::dem {

using BodySurface = std::variant<std::shared_ptr<const geometry::MeshIndex>, geometry::Cylinder>;

// Where a sphere centre meets a surface, in the body frame.
struct SurfaceContact {
  Vec3 point;              // closest surface point
  Vec3 normal;             // unit, from the centre towards the surface (the law's i -> j)
  double centre_distance;  // signed: negative when the centre has gone through the surface
};

// The contact of a centre within `reach` in front of the surface, or behind it up to `depth` (at
// most as deep as the shape answers, reach_limit), if any. A mesh gives the closest point of all
// its triangles, so a sphere on a shared edge gets one contact, not two. With a `face` region (a
// particle's, kept from step to step) a mesh answers from it while the centre stays inside
// (geometry::FaceRegion): the same contact; a cylinder needs none, and answers at any depth.
inline std::optional<SurfaceContact> surface_contact(
    const geometry::MeshIndex& mesh, const Vec3& centre, double reach,
    geometry::FaceRegion* face = nullptr, double depth = std::numeric_limits<double>::infinity()) {
  // Behind the surface, look deep: a centre squeezed through a tool deeper than its contact reach
  // must still be pushed back, or it crosses the tool unseen.
  depth = std::min(depth, mesh.query_radius());
  if (norm_squared(centre - mesh.centre()) > std::pow(mesh.radius() + std::max(reach, depth), 2))
    return std::nullopt;
  const auto hit = face ? mesh.closest(centre, depth, *face) : mesh.closest(centre, depth);
  if (!hit) return std::nullopt;
  // The pseudo-normal tells the side on edges and corners as the face normal does on faces.
  const bool behind = dot(centre - hit->point, hit->outward) < 0.0;
  if (!behind && hit->distance > reach) return std::nullopt;
  const Vec3 normal = behind                 ? -hit->outward
                      : hit->distance == 0.0 ? -mesh.normal(hit->triangle)
                                             : (1.0 / hit->distance) * (hit->point - centre);
  return SurfaceContact{hit->point, normal, behind ? -hit->distance : hit->distance};
}

std::optional<SurfaceContact> surface_contact(
    const geometry::Cylinder& cylinder, const Vec3& centre, double reach,
    geometry::FaceRegion* face = nullptr, double depth = std::numeric_limits<double>::infinity());

// The farthest `reach` that surface_contact answers for the shape.
inline double reach_limit(const geometry::MeshIndex& mesh) {
  return mesh.query_radius();
}
inline double reach_limit(const geometry::Cylinder&) {
  return std::numeric_limits<double>::infinity();
}

// The shape a BodySurface alternative holds.
inline const geometry::MeshIndex& shape_of(const std::shared_ptr<const geometry::MeshIndex>& mesh) {
  return *mesh;
}
inline const geometry::Cylinder& shape_of(const geometry::Cylinder& cylinder) {
  return cylinder;
}

}  // namespace spreadsim::dem
