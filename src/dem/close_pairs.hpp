#pragma once
// The pairs of the neighbour list that the force loop looks at: those that lay within the reach
// bound plus a margin when the set was last made. A pair further apart cannot come within reach
// before one of its particles has moved margin / 2 from where it was then, so the set is made
// again (from the neighbour list, by each thread for its rows) only when some particle has, when
// the list is rebuilt or the state restored. A list must hold every pair that could come within
// reach before the next rebuild, so even in a dense pile a third of its pairs lie beyond reach
// plus the margin (on a falling packing nine in ten); the force loop no longer reads them. The
// set keeps the list's order, so the forces are summed as over the whole list: the results are
// the same bit for bit. Each entry carries its pair's particles and periodic image, copied from
// the list when the set is made, so that the force loop reads one stream in order instead of
// three arrays at the pair's index. While a set stands it holds
// its pairs' contact history too, in its own order: the force loop then reads and writes the
// history as one dense stream, not at the pairs' places among all the listed pairs, whose gaps it
// had to ask for ahead. The list gets the history back before it is
// rebuilt, before the set is made again, and in a checkpoint (see CpuForceLoop::return_history).
//
// Between rebuilds a set is made again only near the particles that moved: each particle keeps
// the position it had when its pairs were last looked at (its reference), and a pair is left out
// only while its particles' references lie beyond reach plus the margin. A particle that then
// moves margin / 2 from its reference has its pairs looked at again, from the references as they
// become (its own is its position now), so a pair left out stays beyond reach while neither of
// its particles has moved margin / 2 from its reference. In the spread stage a few particles by
// the tool move, while the bed lies still: the rows of the others are not read.
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "core/vec3.hpp"
#include "dem/contact_law.hpp"
#include "dem/threading.hpp"

namespace spreadsim::dem {

// The margin as a share of the neighbour skin: a pile keeps its set for long, while a falling
// particle (moving about a skin between rebuilds) has it made again several times per rebuild.
// A tenth, not a quarter: on the pile the set holds a fifth fewer pairs and is made again a few
// times more often, which costs far less than the filter saves (bench/README.md, "Close pairs").
inline constexpr double kClosePairMarginOfSkin = 0.1;

// Pair `index` of the neighbour list: owner i, partner j and the partner's periodic image, with
// the pair's constants R* and sqrt(m*), worked out when the set is made. On the force loop's
// lanes their two divisions and a square root cost more than reading them here (the law's lanes
// are bound by divisions and square roots).
struct ClosePair {
  std::uint32_t index, i, j;
  std::uint8_t image;
  double effective_radius, root_effective_mass;
};

// For each particle, the listed pairs where it is the partner, in ascending order: the pairs of a
// particle that moved are its own row and these.
class PartnerIndex {
 public:
  void build(const std::vector<std::uint32_t>& partner, std::size_t particle_count);
  void clear() { start_.clear(); }
  bool built() const { return !start_.empty(); }
  std::span<const std::uint32_t> pairs_of(std::uint32_t particle) const {
    return {pairs_.data() + start_[particle], pairs_.data() + start_[particle + 1]};
  }

 private:
  std::vector<std::uint32_t> start_, pairs_;
};

struct ClosePairs {
  double margin = std::numeric_limits<double>::infinity();  // infinite: every listed pair
  // Each range's, in ascending pair index.
  std::vector<OwnCacheLines<std::vector<ClosePair>>> per_range;
  // Beside each entry of per_range: its pair's history, live while the list marks it touching.
  std::vector<OwnCacheLines<std::vector<ContactHistory>>> history;
  // Each particle's reference: its position then less the drift frame's shift then.
  std::vector<Vec3> position_at_refresh;
  // Per range: the farthest any of its particles lay from its position at the neighbour build
  // when the set was made.
  std::vector<double> farthest_from_build;
  bool stale = true;        // made again from every listed pair at the next forces
  bool some_moved = false;  // made again near the particles that moved, at the next forces
  // While the sets are made again near them: the particles that moved (ascending), flagged.
  std::vector<std::uint32_t> moved;
  std::vector<std::uint8_t> is_moved;
  PartnerIndex partners;  // of the list the sets are of; built when first needed

  // Drops every range's set with its history: at a rebuild, once the list has the history back,
  // and at a restore, whose list brings its own.
  void clear_sets() {
    per_range.clear();
    history.clear();
    partners.clear();
  }

  // A particle that has moved further than this (squared) since the set was made asks for it to
  // be made again. The threshold is a little under margin / 2, so that rounding in the distances
  // cannot let a pair in.
  double limit_squared() const {
    const double limit = 0.49 * margin;
    return limit * limit;
  }
};

// When some particle has moved the limit from its reference, the pairs of every particle that has
// moved this share of it are looked at again: those that would pass the limit in the next steps
// take new references with it, so that the sets are not made again at every step.
inline constexpr double kMovedShareOfLimit = 0.5;
// Beyond this share of the particles moved, a set is made from the whole list: one pass over the
// listed pairs in order, which beats finding and sorting the moved particles' pairs well before
// most have moved (bench/README.md, "Close pairs made again near the particles that moved").
inline constexpr double kMostParticlesMoved = 0.1;

// The particles that have moved further than `share` of the set's limit from their references
// (positions less the drift frame's `shift`, dem/drift_frame.hpp), ascending; none when more than
// `at_most` have (the search stops there).
std::optional<std::vector<std::uint32_t>> particles_beyond(double share, const ClosePairs& sets,
                                                           const std::vector<Vec3>& position,
                                                           const Vec3& shift, std::size_t at_most);

}  // namespace spreadsim::dem
