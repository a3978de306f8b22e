#include "geometry/pseudo_normals.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <utility>

namespace spreadsim::geometry {
namespace {

// One id per distinct corner position.
std::vector<std::uint32_t> weld_by_position(const TriangleMesh& mesh) {
  std::map<std::tuple<double, double, double>, std::uint32_t> first_at;
  std::vector<std::uint32_t> id(mesh.vertices.size());
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    const Vec3& p = mesh.vertices[v];
    id[v] = first_at.try_emplace({p.x, p.y, p.z}, static_cast<std::uint32_t>(v)).first->second;
  }
  return id;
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

}  // namespace

std::vector<std::array<Vec3, 6>> feature_normals(const TriangleMesh& mesh) {
  const std::vector<std::uint32_t> id = weld_by_position(mesh);
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::pair<Vec3, int>>
      edge_sum;  // normal sum, faces
  std::vector<Vec3> corner_sum(mesh.vertices.size(), Vec3{});
  const auto edge_key = [&](std::size_t t, int k) {
    const std::uint32_t a = id[mesh.triangles[t][k]], b = id[mesh.triangles[t][(k + 1) % 3]];
    return std::pair{std::min(a, b), std::max(a, b)};
  };
  for (std::size_t t = 0; t < mesh.size(); ++t) {
    const Vec3 n = mesh.normal(t);
    for (int k = 0; k < 3; ++k) {
      auto& [sum, faces] = edge_sum[edge_key(t, k)];
      sum += n;
      ++faces;
      corner_sum[id[mesh.triangles[t][k]]] += corner_angle(mesh, t, k) * n;
    }
  }
  // The rim of an open sheet has no other side: a point beyond it is outside whatever its side of
  // the sheet's plane (above the top edge of a wall, just behind its plane, it is not in the wall).
  std::vector<std::uint8_t> on_rim(mesh.vertices.size(), 0);
  for (std::size_t t = 0; t < mesh.size(); ++t)
    for (int k = 0; k < 3; ++k)
      if (edge_sum[edge_key(t, k)].second == 1) {
        on_rim[id[mesh.triangles[t][k]]] = 1;
        on_rim[id[mesh.triangles[t][(k + 1) % 3]]] = 1;
      }
  std::vector<std::array<Vec3, 6>> normals(mesh.size());
  for (std::size_t t = 0; t < mesh.size(); ++t) {
    const Vec3 n = mesh.normal(t);
    for (int k = 0; k < 3; ++k) {
      const auto& [sum, faces] = edge_sum[edge_key(t, k)];
      normals[t][k] = faces == 1 ? Vec3{} : unit_or(sum, n);
      const std::uint32_t corner = id[mesh.triangles[t][k]];
      normals[t][3 + k] = on_rim[corner] ? Vec3{} : unit_or(corner_sum[corner], n);
    }
  }
  return normals;
}

}  // namespace spreadsim::geometry
