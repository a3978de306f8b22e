#pragma once
// A rigid surface made of triangles, in its own body frame. Geometry only: no physics.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/vec3.hpp"

namespace spreadsim::geometry {

struct TriangleMesh {
  std::string name;
  std::vector<Vec3> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;  // counter-clockwise seen from outside

  std::size_t size() const { return triangles.size(); }
  const Vec3& corner(std::size_t t, int k) const { return vertices[triangles[t][k]]; }
  // Unit normal by the right-hand rule over the corners (outward for counter-clockwise order).
  Vec3 normal(std::size_t t) const;
  double area() const;
  void append(const TriangleMesh& other);
};

// The mesh with corners at identical positions merged into one vertex (kept in the order they
// first appear), so that parts appended separately or an STL file's facets share their edges.
TriangleMesh with_shared_corners(const TriangleMesh& mesh);

struct Box3 {
  Vec3 min, max;
};
Box3 bounding_box(const TriangleMesh& mesh);

}  // namespace spreadsim::geometry
