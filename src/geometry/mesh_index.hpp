#pragma once
// Closest-point queries against a triangle mesh, accelerated by a uniform grid of triangle lists
// in the mesh's body frame (built once: the mesh is rigid, particles are moved into its frame).
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include "geometry/closest_point.hpp"
#include "geometry/triangle_mesh.hpp"

namespace spreadsim::geometry {

struct MeshPoint {
  Vec3 point;
  double distance = 0.0;
  std::uint32_t triangle = 0;
  Feature feature = Feature::face;
  // The outward pseudo-normal of the feature the point lies on: a point p is behind the surface
  // when dot(p - point, outward) < 0, on faces, edges and corners alike (zero on the rim of an
  // open sheet, where nothing is behind).
  Vec3 outward;
};

// Where a point's closest point on a mesh is the projection onto one face: while the point stays
// closer than `radius` to `anchor`, it projects inside that face and every other triangle lies
// farther, so the answer is the face's without a look at the others.
struct FaceRegion {
  Vec3 anchor;
  double radius_squared = -1.0;  // below zero: no region
  std::uint32_t triangle = 0;
};

class MeshIndex {
 public:
  // `query_radius`: the largest distance queries will ask about; cells are that size at least.
  MeshIndex(TriangleMesh mesh, double query_radius);

  // The single closest point of the whole mesh within `max_distance` (<= query_radius), so a
  // sphere touching two faces at their shared edge gets one contact, not two.
  std::optional<MeshPoint> closest(const Vec3& p, double max_distance) const;
  // The same answer, from the face of `region` while p lies in it; otherwise looked up, and
  // `region` becomes the face region around p (none where p's closest point is not on a face).
  // For a point that moves little between queries, as a particle does between steps.
  std::optional<MeshPoint> closest(const Vec3& p, double max_distance, FaceRegion& region) const;
  const TriangleMesh& mesh() const { return mesh_; }
  const Vec3& normal(std::uint32_t triangle) const { return tests_[triangle].normal; }
  // The outward pseudo-normal of a triangle's edge k (corners k, k+1) or corner k.
  const Vec3& edge_normal(std::uint32_t triangle, int k) const {
    return feature_normals_[triangle][k];
  }
  const Vec3& corner_normal(std::uint32_t triangle, int k) const {
    return feature_normals_[triangle][3 + k];
  }
  // Centre and radius of a sphere enclosing the mesh, for a quick rejection.
  const Vec3& centre() const { return centre_; }
  double radius() const { return radius_; }
  // The farthest distance closest() can answer: the radius it was built for (its cells may be
  // larger, where the mesh's box would need too many).
  double query_radius() const { return query_radius_; }

 private:
  long cell_index(const Vec3& p) const;  // -1 outside the grid
  // What the query learns of triangle t from its plane and its edges' lines, without Ericson's
  // regions: p's signed distance from the plane, and how far p's projection lies outside the
  // triangle's farthest edge line (below zero: it projects strictly inside, the closest point is
  // the projection). The closest point's squared distance is at least from_plane^2 + outside^2.
  struct PlaneView {
    double from_plane, outside;
    double squared_lower_bound() const {
      return from_plane * from_plane + (outside > 0.0 ? outside * outside : 0.0);
    }
  };
  PlaneView view_of(std::uint32_t t, const Vec3& p) const;  // (inline, below)
  double from_plane(std::uint32_t t, const Vec3& p) const {
    return dot(p - tests_[t].corner, tests_[t].normal);
  }
  std::optional<MeshPoint> closest_in_cell(const Vec3& p, double max_distance, long cell) const;
  std::optional<MeshPoint> closest_and_region(const Vec3& p, double max_distance,
                                              FaceRegion& region) const;
  // The closest point as the projection onto face t, `from_plane` in front of it: the same
  // arithmetic wherever it is found, so that both closest() give the same bits.
  MeshPoint on_face(const Vec3& p, std::uint32_t t, double from_plane) const {
    return MeshPoint{p - from_plane * normal(t), std::sqrt(from_plane * from_plane), t,
                     Feature::face, normal(t)};
  }
  FaceRegion face_region(const Vec3& p, long cell, std::uint32_t face) const;
  TriangleMesh mesh_;
  // Per triangle: its plane (unit normal, zero for no area, through its first corner) and, for each
  // edge k (corners k, k+1), the unit vector in its plane pointing into the triangle across that
  // edge and its value at the edge, so that p projects outside edge k by at_edge[k] -
  // dot(inward[k], p).
  struct TriangleTests {
    Vec3 normal, corner;
    std::array<Vec3, 3> inward;
    std::array<double, 3> at_edge;
  };
  std::vector<TriangleTests> tests_;
  std::vector<std::array<Vec3, 6>>
      feature_normals_;  // per triangle: its 3 edges, then its 3 corners
  Box3 box_;
  double query_radius_ = 0.0, cell_size_ = 0.0, inverse_cell_size_ = 0.0;
  std::array<long, 3> cells_{1, 1, 1};
  std::vector<std::uint32_t> cell_start_, cell_triangles_;
  Vec3 centre_;
  double radius_ = 0.0;
};

inline std::optional<MeshPoint> MeshIndex::closest(const Vec3& p, double max_distance,
                                                   FaceRegion& region) const {
  if (norm_squared(p - region.anchor) < region.radius_squared) {
    const double distance = from_plane(region.triangle, p);
    if (distance * distance > max_distance * max_distance) return std::nullopt;
    return on_face(p, region.triangle, distance);
  }
  return closest_and_region(p, max_distance, region);
}

inline MeshIndex::PlaneView MeshIndex::view_of(std::uint32_t t, const Vec3& p) const {
  const TriangleTests& test = tests_[t];
  const double outside =
      std::max({test.at_edge[0] - dot(test.inward[0], p), test.at_edge[1] - dot(test.inward[1], p),
                test.at_edge[2] - dot(test.inward[2], p)});
  return {from_plane(t, p), outside};
}

}  // namespace spreadsim::geometry
