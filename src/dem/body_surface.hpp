#pragma once
// The surface of a rigid body in its own frame, and the one contact a particle makes with it.
// A triangle mesh (STL parts, segmented rollers, walls) or an analytic cylinder.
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

// The contact of a centre within `reach` in front of the surface, or behind it at any depth the
// shape answers (reach_limit), if any. A mesh gives the closest point of all its triangles, so a
// sphere on a shared edge gets one contact, not two.
std::optional<SurfaceContact> surface_contact(const geometry::MeshIndex& mesh, const Vec3& centre,
                                              double reach);
std::optional<SurfaceContact> surface_contact(const geometry::Cylinder& cylinder,
                                              const Vec3& centre, double reach);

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
