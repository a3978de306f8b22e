#pragma once
// A roller whose surface is rough: the segmented roller's radius displaced at every vertex by a
// random field of the given Ra, drawn with a Gaussian autocorrelation exp(-r^2 / l^2) along the
// circumference and along the axis (the reference data fix Ra and two wavelengths, not the
// spectrum: the Gaussian one is an assumption, docs/guide/kinematics.md). Along the axis the
// field repeats with the periodic width, so every periodic image of a particle meets the same
// surface.
#include <cstdint>

#include "geometry/triangle_mesh.hpp"

namespace spreadsim::geometry {

struct Roughness {
  double ra_m = 0.0;           // arithmetic mean deviation of the radius
  double correlation_m = 0.0;  // l of the autocorrelation, along the surface
  std::uint64_t seed = 1;
};

// Vertices a quarter of the correlation length apart (at least `segments` around), from y_begin
// to y_end on a grid that divides `period`; triangles as make_roller's, outward.
TriangleMesh make_rough_roller(double diameter, int segments, double y_begin, double y_end,
                               double period, const Roughness& roughness);

// The triangles make_rough_roller would make (to refuse a mesh too fine before building it).
std::size_t rough_roller_triangles(double diameter, int segments, double y_begin, double y_end,
                                   double period, double correlation_m);

}  // namespace spreadsim::geometry
