#pragma once
// Which particles can touch a rigid body before the list is next redone: those whose centre, where
// it was at the last neighbour build carried along by the drift frame (dem/drift_frame.hpp) to
// when the list is made, lay within reach + skin of the surface where the body was then. A
// particle moves at most skin/2 from its build position in that frame before the neighbour list is
// rebuilt, and the body list is redone whenever the body could have moved skin/2 relative to the
// frame (its translation less the frame's plus its turn times the surface's distance from the
// axis), so no other particle can come within reach. Behind a mesh's surface the candidates are
// looked for as deep as its index answers, and the force loop looks a skin less deep
// (CpuForceLoop::depth_behind), so a centre pushed through cannot come into view unlisted either.
// Bed, reservoir and piston are each near a small part of the powder; the body loop visits these
// particles only. Plane walls keep the same lists (a plane moves like a body without a turn), so a
// floor no longer looks at every particle of a deep bed at every step.
#include <cstdint>
#include <limits>
#include <vector>

#include "dem/body_surface.hpp"
#include "motion/motion_law.hpp"

namespace spreadsim::dem {

// How far any point of the surface can move for a turn of one radian about the motion's axis
// (through the body's reference point). Infinite where the answer is not bounded.
double rotation_lever(const BodySurface& surface, const Vec3& axis);

// An upper bound of how far any point of the surface moved between two states of its body,
// relative to a frame that moved by `frame_moved` meanwhile (dem/drift_frame.hpp).
inline double surface_displacement(const motion::BodyState& from, const motion::BodyState& to,
                                   double lever, const Vec3& frame_moved) {
  const double turn = std::abs(to.angle - from.angle);
  return norm(to.position - from.position - frame_moved) + (turn > 0.0 ? turn * lever : 0.0);
}

// One range's candidates for one body: ascending indices within the range's rows.
struct BodyCandidates {
  std::vector<std::uint32_t> particles;
  // Per candidate of a mesh body, the face region its last closest point came from.
  std::vector<geometry::FaceRegion> faces;
  motion::BodyState state;            // where the body was when they were found
  Vec3 frame_shift;                   // and the drift frame's shift since the build then
  std::int64_t neighbour_build = -1;  // the list build whose positions they were found from
  long begin = 0, end = 0;            // the particle range they cover

  bool still_valid(std::int64_t build, long range_begin, long range_end,
                   const motion::BodyState& now, const Vec3& shift, double lever,
                   double skin) const {
    return build == neighbour_build && range_begin == begin && range_end == end &&
           surface_displacement(state, now, lever, shift - frame_shift) <= 0.5 * skin;
  }
};

}  // namespace spreadsim::dem
