#pragma once
// The simulation box: bounds and which axes wrap around.
#include <array>
#include <cmath>
#include <limits>

#include "core/vec3.hpp"

namespace spreadsim::dem {

struct Domain {
  Vec3 min;
  Vec3 max;
  std::array<bool, 3> periodic{false, false, false};

  double length(int axis) const { return max[axis] - min[axis]; }
  // Maps a position on a periodic axis back into [min, max); open axes are left alone.
  Vec3 wrapped(Vec3 p) const {
    for (int axis = 0; axis < 3; ++axis) {
      if (!periodic[axis]) continue;
      const double l = length(axis);
      p[axis] -= l * std::floor((p[axis] - min[axis]) / l);
      if (p[axis] >= max[axis]) p[axis] = min[axis];  // guards rounding at the upper face
    }
    return p;
  }
  bool contains(const Vec3& p) const {
    for (int axis = 0; axis < 3; ++axis)
      if (p[axis] < min[axis] || p[axis] > max[axis]) return false;
    return true;
  }
};

// An axis-aligned box, unbounded unless told otherwise.
struct Bounds {
  static constexpr double huge = std::numeric_limits<double>::infinity();
  Vec3 min{-huge, -huge, -huge};
  Vec3 max{huge, huge, huge};
  bool contains(const Vec3& p) const {
    for (int axis = 0; axis < 3; ++axis)
      if (!(p[axis] >= min[axis] && p[axis] <= max[axis])) return false;
    return true;
  }
};

}  // namespace spreadsim::dem
