// How the force loop's close pairs are made again: from every listed pair of a range after a
// rebuild or a restore, and near the particles that moved in between (dem/close_pairs.hpp).
#include <algorithm>
#include <cmath>
#include <utility>

#include "dem/cpu_force_loop.hpp"
#include "dem/threading.hpp"

namespace spreadsim::dem {

ClosePair CpuForceLoop::close_pair(std::uint32_t k) const {
  const auto& p = world_.particles;
  const auto& nl = neighbours_;
  const std::uint32_t i = nl.owner[k], j = nl.partner[k];
  return {k,
          i,
          j,
          nl.image[k],
          effective_radius(p.radius[i], p.radius[j]),
          root_effective_mass(p.mass[i], p.mass[j])};
}

// This range's part of the close pairs, from its rows of the neighbour list, with their history.
// A pair left out is beyond reach until the set is next made, so it is not touching. The range's
// old set is of the same rows (a rebuild, which may move the ranges, empties the sets first).
void CpuForceLoop::refresh_close_pairs(int range, std::uint32_t row_begin, std::uint32_t row_end) {
  const auto& p = world_.particles;
  auto& nl = neighbours_;
  return_history(range, nl);
  std::vector<ClosePair>& close = close_pairs_.per_range[range];
  std::vector<ContactHistory>& history = close_pairs_.history[range];
  close.clear();
  history.clear();
  for (std::uint32_t k = nl.row_start[row_begin]; k < nl.row_start[row_end]; ++k) {
    if (!within_reach(k, close_pairs_.margin)) {
      nl.touching[k] = 0;
      continue;
    }
    close.push_back(close_pair(k));
    history.push_back(nl.history[k]);
  }
  // The positions the drift measures from, and how far the farthest lies from its build position
  // (see squared_drift_needing_a_test), both in the drift frame.
  const std::vector<Vec3>& built = nl.positions_at_build();
  const Vec3 shift = frame_.shift();
  double farthest = 0.0;  // squared
  for (std::uint32_t i = row_begin; i < row_end; ++i) {
    const Vec3 reference = p.position[i] - shift;
    close_pairs_.position_at_refresh[i] = reference;
    farthest = std::max(farthest, norm_squared(reference - built[i]));
  }
  close_pairs_.farthest_from_build[range] = std::sqrt(farthest);
}

// The moved particles whose rows are in [row_begin, row_end).
std::span<const std::uint32_t> CpuForceLoop::moved_in_rows(std::uint32_t row_begin,
                                                           std::uint32_t row_end) const {
  const auto& moved = close_pairs_.moved;
  const auto first = std::lower_bound(moved.begin(), moved.end(), row_begin);
  return {first, std::lower_bound(first, moved.end(), row_end)};
}

// The listed pairs of the range's rows with a particle that moved, ascending: the moved owners'
// rows and the pairs where a moved particle is the partner.
std::vector<std::uint32_t> CpuForceLoop::pairs_of_moved_particles(std::uint32_t row_begin,
                                                                  std::uint32_t row_end) const {
  const auto& nl = neighbours_;
  const std::uint32_t first_pair = nl.row_start[row_begin], end_pair = nl.row_start[row_end];
  std::vector<std::uint32_t> pairs;
  for (const std::uint32_t i : moved_in_rows(row_begin, row_end))
    for (std::uint32_t k = nl.row_start[i]; k < nl.row_start[i + 1]; ++k) pairs.push_back(k);
  for (const std::uint32_t j : close_pairs_.moved)
    for (const std::uint32_t k : close_pairs_.partners.pairs_of(j))
      if (k >= first_pair && k < end_pair) pairs.push_back(k);
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

// Whether listed pair k must stay in the set: its particles' references, as they are once the
// moved particles take their positions now (in the drift frame), lie within the reach bound plus
// the margin.
bool CpuForceLoop::references_within_margin(std::uint32_t k, const Vec3& shift) const {
  const auto reference = [&](std::uint32_t i) {
    return close_pairs_.is_moved[i] ? world_.particles.position[i] - shift
                                    : close_pairs_.position_at_refresh[i];
  };
  const auto& nl = neighbours_;
  return within_reach(k, reference(nl.owner[k]), reference(nl.partner[k]), close_pairs_.margin);
}

// This range's set made again near the particles that moved: of their pairs, those that are not
// in the set and now must be go in, in list order; the rest stays as it is, with its history. A
// pair that has left the margin stays too (the force loop's reach test skips it) until the set is
// made from the whole list again: so only the entries after the first new pair move.
void CpuForceLoop::refresh_close_pairs_near_moved(int range, std::uint32_t row_begin,
                                                  std::uint32_t row_end) {
  std::vector<ClosePair>& close = close_pairs_.per_range[range];
  std::vector<ContactHistory>& history = close_pairs_.history[range];
  std::vector<std::uint32_t> entering;
  const Vec3 shift = frame_.shift();
  auto in_set = close.begin();
  for (const std::uint32_t k : pairs_of_moved_particles(row_begin, row_end)) {
    in_set = std::lower_bound(
        in_set, close.end(), k,
        [](const ClosePair& pair, std::uint32_t index) { return pair.index < index; });
    const bool listed = in_set != close.end() && in_set->index == k;
    if (!listed && references_within_margin(k, shift)) entering.push_back(k);
  }
  insert_close_pairs(entering, close, history);
  // The moved particles' references become their positions now: the farthest a reference of the
  // range lies from its build position grows at most to theirs (a bound is all the drift needs).
  const std::vector<Vec3>& built = neighbours_.positions_at_build();
  double farthest = close_pairs_.farthest_from_build[range];
  for (const std::uint32_t i : moved_in_rows(row_begin, row_end))
    farthest = std::max(farthest, norm(world_.particles.position[i] - shift - built[i]));
  close_pairs_.farthest_from_build[range] = farthest;
}

// Merges the ascending pairs `entering` (none in the set) into a set, from the back: an entry
// moves only if a new pair comes before it. A pair outside the set was not touching.
void CpuForceLoop::insert_close_pairs(const std::vector<std::uint32_t>& entering,
                                      std::vector<ClosePair>& close,
                                      std::vector<ContactHistory>& history) const {
  std::size_t from = close.size(), to = close.size() + entering.size(), left = entering.size();
  close.resize(to);
  history.resize(to);
  while (left > 0) {
    --to;
    if (from > 0 && close[from - 1].index > entering[left - 1]) {
      --from;
      close[to] = close[from];
      history[to] = history[from];
    } else {
      --left;
      close[to] = close_pair(entering[left]);
      history[to] = {};
    }
  }
}

// Before the forces: which particles moved, and the index of their pairs (once per list). When
// most have moved (powder carried as a whole, as by the piston), the sets are made from the whole
// list instead, which costs less than looking at most pairs from both sides.
void CpuForceLoop::find_moved_particles() {
  auto& sets = close_pairs_;
  const auto at_most =
      static_cast<std::size_t>(kMostParticlesMoved * static_cast<double>(world_.particles.size()));
  auto moved = particles_beyond(kMovedShareOfLimit, sets, world_.particles.position, frame_.shift(),
                                at_most);
  if (!moved) {
    sets.stale = true;
    return;
  }
  sets.moved = std::move(*moved);
  if (!sets.partners.built()) sets.partners.build(neighbours_.partner, world_.particles.size());
  sets.is_moved.resize(world_.particles.size());
  for (const std::uint32_t i : sets.moved) sets.is_moved[i] = 1;
}

// After the forces, once every range has read the references as they were.
void CpuForceLoop::take_references_of_moved_particles() {
  auto& sets = close_pairs_;
  const Vec3 shift = frame_.shift();
  for (const std::uint32_t i : sets.moved) {
    sets.position_at_refresh[i] = world_.particles.position[i] - shift;
    sets.is_moved[i] = 0;
  }
  sets.moved.clear();
}

void CpuForceLoop::return_history(int range, NeighbourList& list) const {
  for_each_touching_close_pair(range, [&](const ClosePair& pair, const ContactHistory& history) {
    list.history[pair.index] = history;
  });
}

// The ranges' sets are their rows' pairs in list order, and the ranges follow each other in it.
std::vector<NeighbourList::LiveContact> CpuForceLoop::live_contacts_of_sets() const {
  std::vector<NeighbourList::LiveContact> live;
  for (int range = 0; range < static_cast<int>(close_pairs_.per_range.size()); ++range)
    for_each_touching_close_pair(range, [&](const ClosePair& pair, const ContactHistory& history) {
      live.push_back({pair.i, pair.j, history});
    });
  return live;
}

// Each range's pairs are its own rows' pairs, so the ranges return theirs side by side.
void CpuForceLoop::return_history(NeighbourList& list) const {
  const int ranges = static_cast<int>(close_pairs_.per_range.size());
#pragma omp parallel for schedule(static, 1) if (worth_threading(world_.particles.size()))
  for (int range = 0; range < ranges; ++range) return_history(range, list);
}

}  // namespace spreadsim::dem
