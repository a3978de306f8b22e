#include "geometry/triangle_mesh.hpp"

#include <algorithm>
#include <map>
#include <tuple>

namespace spreadsim::geometry {

Vec3 TriangleMesh::normal(std::size_t t) const {
  const Vec3 n = cross(corner(t, 1) - corner(t, 0), corner(t, 2) - corner(t, 0));
  const double length = norm(n);
  return length > 0.0 ? (1.0 / length) * n : Vec3{};
}

double TriangleMesh::area() const {
  double sum = 0.0;
  for (std::size_t t = 0; t < size(); ++t)
    sum += 0.5 * norm(cross(corner(t, 1) - corner(t, 0), corner(t, 2) - corner(t, 0)));
  return sum;
}

void TriangleMesh::append(const TriangleMesh& other) {
  const auto offset = static_cast<std::uint32_t>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const auto& t : other.triangles)
    triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
}

TriangleMesh with_shared_corners(const TriangleMesh& mesh) {
  TriangleMesh shared{mesh.name, {}, {}};
  std::map<std::tuple<double, double, double>, std::uint32_t> vertex_at;
  for (const auto& triangle : mesh.triangles) {
    std::array<std::uint32_t, 3> corners{};
    for (int k = 0; k < 3; ++k) {
      const Vec3& v = mesh.vertices[triangle[k]];
      const auto [it, inserted] = vertex_at.try_emplace(
          {v.x, v.y, v.z}, static_cast<std::uint32_t>(shared.vertices.size()));
      if (inserted) shared.vertices.push_back(v);
      corners[k] = it->second;
    }
    shared.triangles.push_back(corners);
  }
  return shared;
}

Box3 bounding_box(const TriangleMesh& mesh) {
  Box3 box{{1e300, 1e300, 1e300}, {-1e300, -1e300, -1e300}};
  for (const Vec3& v : mesh.vertices)
    for (int a = 0; a < 3; ++a) {
      box.min[a] = std::min(box.min[a], v[a]);
      box.max[a] = std::max(box.max[a], v[a]);
    }
  return box;
}

}  // namespace spreadsim::geometry
