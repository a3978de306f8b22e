#include "geometry/mesh_index.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "geometry/pseudo_normals.hpp"

namespace spreadsim::geometry {
namespace {

// Cells of a grid with `size`-sized cells starting at `origin` overlapped by [lo, hi] on one axis.
std::pair<long, long> cell_range(double lo, double hi, double origin, double size, long count) {
  const long first = std::clamp(static_cast<long>(std::floor((lo - origin) / size)), 0L, count - 1);
  const long last = std::clamp(static_cast<long>(std::floor((hi - origin) / size)), 0L, count - 1);
  return {first, last};
}

}  // namespace

MeshIndex::MeshIndex(TriangleMesh mesh, double query_radius) : mesh_(std::move(mesh)) {
  if (mesh_.triangles.empty()) throw Error("mesh '" + mesh_.name + "' has no triangles");
  if (!(query_radius > 0.0)) throw Error("mesh query radius must be positive");
  box_ = bounding_box(mesh_);
  // Pad by the query radius so that any point within reach of the mesh lies inside the grid.
  for (int a = 0; a < 3; ++a) {
    box_.min[a] -= query_radius;
    box_.max[a] += query_radius;
  }
  // Cells of the query radius, so that a cell lists few triangles, unless that needs more than
  // max_cells cells.
  constexpr double max_cells = 4e6;
  cell_size_ = query_radius;
  const auto count_cells = [&] {
    double total = 1.0;
    for (int a = 0; a < 3; ++a) {
      cells_[a] =
          std::max(1L, static_cast<long>(std::ceil((box_.max[a] - box_.min[a]) / cell_size_)));
      total *= static_cast<double>(cells_[a]);
    }
    return total;
  };
  while (count_cells() > max_cells) cell_size_ *= 1.25;
  inverse_cell_size_ = 1.0 / cell_size_;
  normals_.reserve(mesh_.size());
  for (std::uint32_t t = 0; t < mesh_.size(); ++t) normals_.push_back(mesh_.normal(t));
  feature_normals_ = feature_normals(mesh_);
  interior_.reserve(mesh_.size());
  for (std::uint32_t t = 0; t < mesh_.size(); ++t) {
    InteriorTest test;
    for (int k = 0; k < 3; ++k) {
      const Vec3& from = mesh_.corner(t, k);
      test.inward[k] = cross(normals_[t], mesh_.corner(t, (k + 1) % 3) - from);
      test.at_edge[k] = dot(test.inward[k], from);
    }
    interior_.push_back(test);
  }

  // Each triangle is listed in every cell its box, grown by the query radius, overlaps; a point's
  // own cell then lists every triangle within the query radius of it.
  const std::size_t cell_count = static_cast<std::size_t>(cells_[0] * cells_[1] * cells_[2]);
  std::vector<std::vector<std::uint32_t>> lists(cell_count);
  for (std::uint32_t t = 0; t < mesh_.size(); ++t) {
    std::array<std::pair<long, long>, 3> range;
    for (int a = 0; a < 3; ++a) {
      const double lo =
          std::min({mesh_.corner(t, 0)[a], mesh_.corner(t, 1)[a], mesh_.corner(t, 2)[a]});
      const double hi =
          std::max({mesh_.corner(t, 0)[a], mesh_.corner(t, 1)[a], mesh_.corner(t, 2)[a]});
      range[a] =
          cell_range(lo - query_radius, hi + query_radius, box_.min[a], cell_size_, cells_[a]);
    }
    for (long z = range[2].first; z <= range[2].second; ++z)
      for (long y = range[1].first; y <= range[1].second; ++y)
        for (long x = range[0].first; x <= range[0].second; ++x)
          lists[static_cast<std::size_t>((z * cells_[1] + y) * cells_[0] + x)].push_back(t);
  }
  cell_start_.assign(cell_count + 1, 0);
  for (std::size_t c = 0; c < cell_count; ++c)
    cell_start_[c + 1] = cell_start_[c] + static_cast<std::uint32_t>(lists[c].size());
  for (const auto& list : lists)
    cell_triangles_.insert(cell_triangles_.end(), list.begin(), list.end());

  centre_ = 0.5 * (box_.min + box_.max);
  radius_ = 0.5 * norm(box_.max - box_.min);
}

long MeshIndex::cell_index(const Vec3& p) const {
  long index = 0, stride = 1;
  for (int a = 0; a < 3; ++a) {
    const double offset = (p[a] - box_.min[a]) * inverse_cell_size_;
    if (offset < 0.0 || offset >= static_cast<double>(cells_[a])) return -1;
    index += stride * static_cast<long>(offset);
    stride *= cells_[a];
  }
  return index;
}

bool MeshIndex::projects_inside(std::uint32_t t, const Vec3& p) const {
  const InteriorTest& test = interior_[t];
  return dot(test.inward[0], p) > test.at_edge[0] && dot(test.inward[1], p) > test.at_edge[1] &&
         dot(test.inward[2], p) > test.at_edge[2];
}

std::optional<MeshPoint> MeshIndex::closest(const Vec3& p, double max_distance) const {
  const long cell = cell_index(p);
  if (cell < 0) return std::nullopt;
  std::optional<MeshPoint> best;
  int best_index = 0;
  double best_squared = max_distance * max_distance;
  for (std::uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
    const std::uint32_t t = cell_triangles_[k];
    // Farther from the triangle's plane than the best so far: cannot be closer.
    const double from_plane = dot(p - mesh_.corner(t, 0), normals_[t]);
    if (from_plane * from_plane > best_squared) continue;
    // Over the face (most queries, on a flat bed or a roller's segments): the projection, at the
    // plane's distance, without the corner and edge regions' tests.
    if (projects_inside(t, p)) {
      best_squared = from_plane * from_plane;
      best = MeshPoint{p - from_plane * normals_[t], 0.0, t, Feature::face, {}};
      best_index = 0;
      continue;
    }
    const TrianglePoint q =
        closest_point_on_triangle(p, mesh_.corner(t, 0), mesh_.corner(t, 1), mesh_.corner(t, 2));
    const double d2 = norm_squared(q.point - p);
    if (d2 > best_squared) continue;
    best_squared = d2;
    best = MeshPoint{q.point, 0.0, t, q.feature, {}};
    best_index = q.index;
  }
  if (!best) return best;
  best->distance = std::sqrt(best_squared);
  switch (best->feature) {
    case Feature::face:
      best->outward = normals_[best->triangle];
      break;
    case Feature::edge:
      best->outward = edge_normal(best->triangle, best_index);
      break;
    case Feature::vertex:
      best->outward = corner_normal(best->triangle, best_index);
      break;
  }
  return best;
}

}  // namespace spreadsim::geometry
