#pragma once
// The frame in which the particles' drift since the neighbour build is measured. A list misses no
// pair while every particle stays within half the skin of its build position *relative to any
// displacement common to all*: a pair's separation changes by the difference of its particles'
// displacements, which a common part leaves alone. When the powder moves as a whole (lifted by
// the piston, falling as a column), each particle soon leaves half the skin of where it was built
// and, measured at rest, the list is built again every few tens of steps for pairs that have not
// changed; measured in a frame moving with most of the powder it stands until the powder's parts
// move apart. The close-pair sets' references (close_pairs.hpp) and the boundaries' candidates
// (body_candidates.hpp) are taken in the same frame. It moves by a constant displacement per
// step, chosen at each build; at rest (no displacement) everything is as without it.
#include <array>
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"

namespace spreadsim::dem {

struct DriftFrame {
  Vec3 per_step;           // the frame's displacement in one step
  std::int64_t steps = 0;  // steps since the neighbour build

  // How far the frame has moved since the build.
  Vec3 shift() const { return static_cast<double>(steps) * per_step; }
};

// The frame's displacement per step for a list built now: the particles' median velocity (each
// component's, over a fixed sample of them) times dt, where the powder moves together: no
// particle then moves faster relative to it than the fastest does at rest (the rebuilds come no
// sooner), and it is at least half as fast as the fastest relative to it. Else none: where most
// of the powder lies still (a bed, a heap pushed by a tool) the frame stays at rest and the run
// is what it was without one. The median keeps most particles still in the frame, so that the
// close-pair sets are made again only near the few that move in it. Along a `periodic` axis the
// frame stays at rest: positions are wrapped into the box at builds only, and must not leave it
// by more than half the skin (bodies reach that far past a periodic width, and no further).
// Neither the median nor the maxima depend on the thread count.
Vec3 common_drift_per_step(const std::vector<Vec3>& velocity, const std::array<bool, 3>& periodic,
                           double dt);

}  // namespace spreadsim::dem
