#pragma once
// The particles' centres and radii in the order of the neighbour grid's cells, which the list
// build's candidate test (dem/candidate_filter.hpp) reads as sequential streams.
#include <cstdint>
#include <vector>

#include "dem/particles.hpp"

namespace spreadsim::dem {

inline constexpr std::uint32_t kCandidateLanes = 8;

// The particles' centres and radii in the order of `members`, and a lane's worth of padding
// after them: a masked load of a last partial lane then stays inside the arrays whatever a
// checker makes of its masked-off lanes.
struct CellOrdered {
  std::vector<double> x, y, z, radius;
  // Copies them in (keeping the arrays' memory from build to build).
  void fill(const std::vector<std::uint32_t>& members, const ParticleStore& particles);
};

}  // namespace spreadsim::dem
