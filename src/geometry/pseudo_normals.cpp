#include "geometry/pseudo_normals.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace spreadsim::geometry {
namespace {

using EdgeKey = std::pair<std::uint32_t, std::uint32_t>;

EdgeKey edge_key(const TriangleMesh& mesh, std::size_t t, int k) {
  const std::uint32_t a = mesh.triangles[t][k], b = mesh.triangles[t][(k + 1) % 3];
  return {std::min(a, b), std::max(a, b)};
}

// The interior angle of triangle t at corner k.
double corner_angle(const TriangleMesh& mesh, std::size_t t, int k) {
  const Vec3& at = mesh.corner(t, k);
  const Vec3 a = mesh.corner(t, (k + 1) % 3) - at, b = mesh.corner(t, (k + 2) % 3) - at;
  return std::atan2(norm(cross(a, b)), dot(a, b));
}

Vec3 unit_or(const Vec3& sum, const Vec3& fallback) {
  const double length = norm(sum);
  return length > 1e-12 ? (1.0 / length) * sum : fallback;
}

struct EdgeFaces {
  Vec3 normal_sum;
  int faces = 0;
};

std::map<EdgeKey, EdgeFaces> edge_faces(const TriangleMesh& mesh) {
  std::map<EdgeKey, EdgeFaces> edges;
  for (std::size_t t = 0; t < mesh.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      EdgeFaces& e = edges[edge_key(mesh, t, k)];
      e.normal_sum += mesh.normal(t);
      ++e.faces;
    }
  return edges;
}

// The rim of an open sheet has no other side: a point beyond it is outside whatever its side of
// the sheet's plane (above the top edge of a wall, just behind its plane, it is not in the wall).
std::vector<std::uint8_t> rim_corners(const TriangleMesh& mesh,
                                      const std::map<EdgeKey, EdgeFaces>& edges) {
  std::vector<std::uint8_t> on_rim(mesh.vertices.size(), 0);
  for (const auto& [key, e] : edges)
    if (e.faces == 1) on_rim[key.first] = on_rim[key.second] = 1;
  return on_rim;
}

}  // namespace

std::vector<std::array<Vec3, 6>> feature_normals(const TriangleMesh& mesh) {
  const TriangleMesh shared = with_shared_corners(mesh);  // same triangles, in the same order
  const auto edges = edge_faces(shared);
  const auto on_rim = rim_corners(shared, edges);
  std::vector<Vec3> corner_sum(shared.vertices.size(), Vec3{});
  for (std::size_t t = 0; t < shared.size(); ++t)
    for (int k = 0; k < 3; ++k)
      corner_sum[shared.triangles[t][k]] += corner_angle(shared, t, k) * shared.normal(t);
  std::vector<std::array<Vec3, 6>> normals(shared.size());
  for (std::size_t t = 0; t < shared.size(); ++t) {
    const Vec3 n = shared.normal(t);
    for (int k = 0; k < 3; ++k) {
      const EdgeFaces& e = edges.at(edge_key(shared, t, k));
      normals[t][k] = e.faces == 1 ? Vec3{} : unit_or(e.normal_sum, n);
      const std::uint32_t corner = shared.triangles[t][k];
      normals[t][3 + k] = on_rim[corner] ? Vec3{} : unit_or(corner_sum[corner], n);
    }
  }
  return normals;
}

}  // namespace spreadsim::geometry
