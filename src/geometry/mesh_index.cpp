#include "geometry/mesh_index.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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

MeshIndex::MeshIndex(TriangleMesh mesh, double query_radius)
    : mesh_(std::move(mesh)), query_radius_(query_radius) {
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
  feature_normals_ = feature_normals(mesh_);
  tests_.reserve(mesh_.size());
  // A triangle of zero area (an STL may hold some) has no plane: its edges lie outside at any
  // point, so it is never a face and its bound rules it out. Its neighbours hold its edges.
  constexpr double nowhere = std::numeric_limits<double>::infinity();
  for (std::uint32_t t = 0; t < mesh_.size(); ++t) {
    TriangleTests test{mesh_.normal(t), mesh_.corner(t, 0), {}, {}};
    if (norm_squared(test.normal) == 0.0) {
      test.at_edge = {nowhere, nowhere, nowhere};
      tests_.push_back(test);
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      const Vec3& from = mesh_.corner(t, k);
      const Vec3 inward = cross(test.normal, mesh_.corner(t, (k + 1) % 3) - from);
      test.inward[k] = (1.0 / norm(inward)) * inward;
      test.at_edge[k] = dot(test.inward[k], from);
    }
    tests_.push_back(test);
  }

  // Each triangle is listed in the cells that hold a point within the query radius of it, so a
  // point's own cell lists every triangle within the query radius of it. The cells its box, grown
  // by the query radius, overlaps are tried: a cell is kept when its centre lies within the query
  // radius plus half the cell's diagonal of the triangle (widened by a millionth against
  // rounding). A slanted triangle, or half of a rectangle, is near far fewer cells than its box.
  const std::size_t cell_count = static_cast<std::size_t>(cells_[0] * cells_[1] * cells_[2]);
  std::vector<std::vector<std::uint32_t>> lists(cell_count);
  const double listing_radius = (1.0 + 1e-6) * (query_radius + 0.5 * std::sqrt(3.0) * cell_size_);
  const auto cell_centre = [&](long x, long y, long z) {
    return box_.min + cell_size_ * Vec3{static_cast<double>(x) + 0.5, static_cast<double>(y) + 0.5,
                                        static_cast<double>(z) + 0.5};
  };
  // The lower bound decides most cells: far off, or over the face (then it is the distance).
  const auto near_cell = [&](std::uint32_t t, const Vec3& centre) {
    const PlaneView view = view_of(t, centre);
    if (view.squared_lower_bound() > listing_radius * listing_radius) return false;
    if (view.outside <= 0.0) return true;
    const TrianglePoint q = closest_point_on_triangle(centre, mesh_.corner(t, 0),
                                                      mesh_.corner(t, 1), mesh_.corner(t, 2));
    return norm(q.point - centre) <= listing_radius;
  };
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
        for (long x = range[0].first; x <= range[0].second; ++x) {
          if (near_cell(t, cell_centre(x, y, z)))
            lists[static_cast<std::size_t>((z * cells_[1] + y) * cells_[0] + x)].push_back(t);
        }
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

std::optional<MeshPoint> MeshIndex::closest(const Vec3& p, double max_distance) const {
  const long cell = cell_index(p);
  if (cell < 0) return std::nullopt;
  return closest_in_cell(p, max_distance, cell);
}

std::optional<MeshPoint> MeshIndex::closest_and_region(const Vec3& p, double max_distance,
                                                       FaceRegion& region) const {
  region = FaceRegion{};
  const long cell = cell_index(p);
  if (cell < 0) return std::nullopt;
  auto hit = closest_in_cell(p, max_distance, cell);
  if (hit && hit->feature == Feature::face) region = face_region(p, cell, hit->triangle);
  return hit;
}

// How far p may move while face t, on which its closest point lies, stays the answer: its
// projection stays inside the face while it moves less than the distance to the face's nearest
// edge line; another triangle u, at least sqrt(bound_u) away, stays farther than t while it moves
// less than half of sqrt(bound_u) - |from_plane|; those not listed in p's cell lie farther than the
// query radius; and p must stay in the grid. Half of the least of these, so that the comparisons
// closest() makes are decided by a margin far above rounding.
FaceRegion MeshIndex::face_region(const Vec3& p, long cell, std::uint32_t face) const {
  const PlaneView own = view_of(face, p);
  const double in_front = std::abs(own.from_plane);
  double nearest_other = query_radius_ * query_radius_;
  for (std::uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k)
    if (const std::uint32_t u = cell_triangles_[k]; u != face)
      nearest_other = std::min(nearest_other, view_of(u, p).squared_lower_bound());
  double room = std::min(-own.outside, 0.5 * (std::sqrt(nearest_other) - in_front));
  for (int a = 0; a < 3; ++a)
    room = std::min({room, p[a] - box_.min[a],
                     box_.min[a] + static_cast<double>(cells_[a]) * cell_size_ - p[a]});
  const double radius = 0.5 * room;
  if (!(radius > 1e-6 * query_radius_)) return FaceRegion{};
  return FaceRegion{p, radius * radius, face};
}

std::optional<MeshPoint> MeshIndex::closest_in_cell(const Vec3& p, double max_distance,
                                                    long cell) const {
  const std::uint32_t first = cell_start_[cell], last = cell_start_[cell + 1];
  // Faces first: most queries (a flat bed, a roller's segments) project inside a triangle. The
  // nearest such projection then rules out every triangle whose lower bound is no nearer, and
  // only the rest go through Ericson's edge and corner regions (most queries: none).
  double best_squared = max_distance * max_distance;
  std::uint32_t best_triangle = 0;
  double best_from_plane = 0.0;
  bool on_a_face = false;
  double nearest_rim_bound = std::numeric_limits<double>::infinity();
  for (std::uint32_t k = first; k < last; ++k) {
    const std::uint32_t t = cell_triangles_[k];
    const PlaneView view = view_of(t, p);
    const double squared = view.from_plane * view.from_plane;
    if (view.outside >= 0.0) {  // on an edge line or outside one: Ericson's regions decide
      nearest_rim_bound = std::min(nearest_rim_bound, view.squared_lower_bound());
    } else if (squared <= best_squared) {
      best_squared = squared;
      best_triangle = t;
      best_from_plane = view.from_plane;
      on_a_face = true;
    }
  }
  const auto ruled_out = [&](double bound) {
    return on_a_face ? bound >= best_squared : bound > best_squared;
  };
  TrianglePoint on_rim;  // the best edge or corner point, where no face is nearer
  bool found = on_a_face;
  for (std::uint32_t k = first; k < last && !ruled_out(nearest_rim_bound); ++k) {
    const std::uint32_t t = cell_triangles_[k];
    const PlaneView view = view_of(t, p);
    if (view.outside < 0.0 || ruled_out(view.squared_lower_bound())) continue;
    const TrianglePoint q =
        closest_point_on_triangle(p, mesh_.corner(t, 0), mesh_.corner(t, 1), mesh_.corner(t, 2));
    const double d2 = norm_squared(q.point - p);
    if (d2 > best_squared) continue;
    best_squared = d2;
    best_triangle = t;
    on_rim = q;
    found = true;
    on_a_face = false;
  }
  if (!found) return std::nullopt;
  if (on_a_face) return on_face(p, best_triangle, best_from_plane);
  const Vec3 outward = on_rim.feature == Feature::face ? normal(best_triangle)
                       : on_rim.feature == Feature::edge
                           ? edge_normal(best_triangle, on_rim.index)
                           : corner_normal(best_triangle, on_rim.index);
  return MeshPoint{on_rim.point, std::sqrt(best_squared), best_triangle, on_rim.feature, outward};
}

}  // namespace spreadsim::geometry
