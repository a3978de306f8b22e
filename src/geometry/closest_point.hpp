#pragma once
// Closest point on a triangle to a point, and which feature (face, edge, vertex) it lies on.
#include "core/vec3.hpp"

namespace spreadsim::geometry {

enum class Feature { face, edge, vertex };

struct TrianglePoint {
  Vec3 point;
  Feature feature = Feature::face;
  int index = 0;  // edge k joins corners k and k+1; vertex k is corner k
};

// Regions by barycentric sign tests (Ericson, Real-Time Collision Detection, 2005, section 5.1.5).
TrianglePoint closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace spreadsim::geometry
