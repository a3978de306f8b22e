#pragma once
// Generated tool and boundary surfaces, in body frames with the axis conventions of spreadsim:
// x spreading, y transverse (periodic), z vertical.
#include "geometry/triangle_mesh.hpp"

namespace spreadsim::geometry {

// The side surface of a roller: a regular polygon of `segments` straight sides around the y axis
// through the origin, circumscribed by the circle of `diameter` (corners on the circle, as a
// segmented roller is built), extruded over y in [y_begin, y_end]. Outward normals.
TriangleMesh make_roller(double diameter, int segments, double y_begin, double y_end);

// A flat rectangle: corner + s*edge_a + t*edge_b for s, t in [0, 1]; normal along edge_a x edge_b.
TriangleMesh make_rectangle(const Vec3& corner, const Vec3& edge_a, const Vec3& edge_b);

// A blade: the closed surface of an upright plate of the given thickness (x) and height (z),
// spanning y in [y_begin, y_end], its lower front edge at the origin. Outward normals.
TriangleMesh make_blade(double thickness, double height, double y_begin, double y_end);

// The part of the plane through `point` with unit `normal` that lies in `box`: a convex polygon of
// 3 to 6 corners as a fan of triangles facing along the normal; empty where the plane misses it.
TriangleMesh plane_in_box(const Vec3& point, const Vec3& normal, const Box3& box);

}  // namespace spreadsim::geometry
