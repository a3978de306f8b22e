#pragma once
// Outward pseudo-normals of a mesh's edges and corners (Baerentzen and Aanaes, "Signed distance
// computation using the angle weighted pseudonormal", IEEE TVCG 11, 2005): the sum of the normals
// of the faces that meet at an edge, and the angle-weighted sum at a corner. With them the sign of
// dot(p - q, n) says on which side of the surface p lies for any closest point q, not only for a
// point inside a face, where the face normal alone decides.
#include <array>
#include <vector>

#include "geometry/triangle_mesh.hpp"

namespace spreadsim::geometry {

// Per triangle: the unit pseudo-normals of its edges 0, 1, 2 (edge k joins corners k and k+1),
// then of its corners 0, 1, 2. Corners at the same position are one corner, so meshes appended
// from separate parts (a blade's faces) or read from STL facets share their edges. An edge or
// corner whose faces cancel (a sheet folded onto itself) takes the triangle's own normal; one on
// the rim of an open sheet (an edge of a single face) has none (zero): no point is behind it.
std::vector<std::array<Vec3, 6>> feature_normals(const TriangleMesh& mesh);

}  // namespace spreadsim::geometry
