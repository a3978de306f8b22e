#include "dem/neighbour_list.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "core/error.hpp"
#include "dem/candidate_filter.hpp"
#include "dem/threading.hpp"

namespace spreadsim::dem {
namespace {

// Thread t's even share [first, last) of `rows` rows, in a team of `team`.
std::pair<std::uint32_t, std::uint32_t> share_of_rows(std::uint32_t rows, int t, int team) {
  const auto at = [&](int k) {
    return static_cast<std::uint32_t>(std::uint64_t{rows} * static_cast<std::uint64_t>(k) /
                                      static_cast<std::uint64_t>(team));
  };
  return {at(t), at(t + 1)};
}

constexpr std::uint8_t image_code(int sx, int sy, int sz) {
  return static_cast<std::uint8_t>((sx + 1) + 3 * (sy + 1) + 9 * (sz + 1));
}

// The 13 neighbour cells "ahead" of a cell in the order of the cell index, whose axes vary from
// fastest (axes[0]) to slowest; with the cell itself they visit every pair once.
std::array<std::array<int, 3>, 13> forward_stencil(const std::array<int, 3>& axes) {
  std::array<std::array<int, 3>, 13> offsets{};
  int k = 0;
  for (int slow = -1; slow <= 1; ++slow)
    for (int middle = -1; middle <= 1; ++middle)
      for (int fast = -1; fast <= 1; ++fast)
        if (slow > 0 || (slow == 0 && middle > 0) || (slow == 0 && middle == 0 && fast > 0)) {
          offsets[k][axes[0]] = fast;
          offsets[k][axes[1]] = middle;
          offsets[k][axes[2]] = slow;
          ++k;
        }
  return offsets;
}

// Stable counting sort of particle indices by cell: start[c] .. start[c + 1] index `members`.
void bucket_by_cell(const std::vector<std::uint32_t>& cell, std::size_t cell_count,
                    std::vector<std::uint32_t>& start, std::vector<std::uint32_t>& members) {
  start.assign(cell_count + 1, 0);
  for (const auto c : cell) ++start[c + 1];
  for (std::size_t c = 0; c < cell_count; ++c) start[c + 1] += start[c];
  members.resize(cell.size());
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (std::uint32_t i = 0; i < cell.size(); ++i) members[fill[cell[i]]++] = i;
}

}  // namespace

void CellOrdered::fill(const std::vector<std::uint32_t>& members, const ParticleStore& particles) {
  for (auto* array : {&x, &y, &z, &radius}) array->resize(members.size() + kCandidateLanes);
  for (std::size_t k = 0; k < members.size(); ++k) {
    const std::uint32_t j = members[k];
    x[k] = particles.position[j].x;
    y[k] = particles.position[j].y;
    z[k] = particles.position[j].z;
    radius[k] = particles.radius[j];
  }
}

std::optional<std::pair<std::uint32_t, std::uint8_t>> NeighbourList::neighbour_cell(
    const std::array<int, 3>& home, const std::array<int, 3>& offset, const Domain& domain) const {
  std::array<int, 3> at{home[0] + offset[0], home[1] + offset[1], home[2] + offset[2]};
  std::array<int, 3> wrap{0, 0, 0};
  for (int axis = 0; axis < 3; ++axis) {
    if (at[axis] >= 0 && at[axis] < cells_per_axis_[axis]) continue;
    if (!domain.periodic[axis]) return std::nullopt;
    wrap[axis] = at[axis] < 0 ? -1 : 1;
    at[axis] -= wrap[axis] * cells_per_axis_[axis];
  }
  return std::pair{cell_index(at), image_code(wrap[0], wrap[1], wrap[2])};
}

// Consecutive cells of the stencil that follow each other in the cell index and are seen through
// the same image hold their candidates side by side: one run each, tested in one pass, in the
// order cell by cell would (so the list is the same).
NeighbourList::ForwardRuns NeighbourList::forward_runs(
    std::uint32_t home, const std::array<std::array<int, 3>, 13>& stencil,
    const Domain& domain) const {
  const std::array<int, 3> at = cell_coordinates(home);
  ForwardRuns runs;
  for (const auto& offset : stencil) {
    const auto neighbour = neighbour_cell(at, offset, domain);
    if (!neighbour) continue;
    const auto [cell, image] = *neighbour;
    CellRun* last = runs.count > 0 ? &runs.run[runs.count - 1] : nullptr;
    if (last && last->image == image && last->last_cell + 1 == cell)
      last->last_cell = cell;
    else
      runs.run[runs.count++] = {cell, cell, image};
  }
  return runs;
}

void NeighbourList::setup_grid(const Domain& domain, double cell_size,
                               const std::vector<Vec3>& positions) {
  for (int axis = 0; axis < 3; ++axis) {
    const double length = domain.length(axis);
    if (!(length > 0.0)) throw Error("domain has no extent along axis " + std::to_string(axis));
    const int n = std::max(1, static_cast<int>(std::floor(length / cell_size)));
    if (domain.periodic[axis] && n < 3)
      throw Error("periodic length " + std::to_string(length) + " m along axis " +
                  std::to_string(axis) + " is shorter than three interaction ranges (" +
                  std::to_string(3 * cell_size) + " m)");
    cells_per_axis_[axis] = n;
    inverse_cell_size_[axis] = n / length;
  }
  order_axes_by_span(domain, positions);
  for (int sz = -1; sz <= 1; ++sz)
    for (int sy = -1; sy <= 1; ++sy)
      for (int sx = -1; sx <= 1; ++sx)
        shifts_[image_code(sx, sy, sz)] = {sx * domain.length(0), sy * domain.length(1),
                                           sz * domain.length(2)};
}

// The particles' cell span along each axis: the one they fill with the most cells varies slowest
// in the cell index, the one with the fewest fastest. Threads split the rows into contiguous
// ranges, so ranges are then slabs across the longest extent, whose faces few pairs cross (on
// the pile, a layer 3 x 1 x 0.38 mm: 1 % of the close pairs across the middle instead of 5 %),
// and a partner ahead lies within a slab's face of cells in memory, not a whole layer's.
void NeighbourList::order_axes_by_span(const Domain& domain, const std::vector<Vec3>& positions) {
  Vec3 low = domain.max, high = domain.min;
  for (const Vec3& x : positions) {
    low = {std::min(low.x, x.x), std::min(low.y, x.y), std::min(low.z, x.z)};
    high = {std::max(high.x, x.x), std::max(high.y, x.y), std::max(high.z, x.z)};
  }
  std::array<int, 3> span{};
  for (int axis = 0; axis < 3; ++axis)
    span[axis] =
        cell_coordinate(axis, high[axis], domain) - cell_coordinate(axis, low[axis], domain) + 1;
  axes_by_stride_ = {0, 1, 2};
  std::stable_sort(axes_by_stride_.begin(), axes_by_stride_.end(),
                   [&](int a, int b) { return span[a] < span[b]; });
}

// Particles outside an open face share the edge cell: still found, just less sparse.
int NeighbourList::cell_coordinate(int axis, double x, const Domain& domain) const {
  const int c = static_cast<int>(std::floor((x - domain.min[axis]) * inverse_cell_size_[axis]));
  return std::clamp(c, 0, cells_per_axis_[axis] - 1);
}

std::uint32_t NeighbourList::cell_index(const std::array<int, 3>& at) const {
  const auto& nc = cells_per_axis_;
  const auto& a = axes_by_stride_;
  return static_cast<std::uint32_t>(at[a[0]] + nc[a[0]] * (at[a[1]] + nc[a[1]] * at[a[2]]));
}

std::array<int, 3> NeighbourList::cell_coordinates(std::uint32_t index) const {
  const auto& nc = cells_per_axis_;
  const auto& a = axes_by_stride_;
  std::array<int, 3> at{};
  at[a[0]] = static_cast<int>(index % static_cast<std::uint32_t>(nc[a[0]]));
  index /= static_cast<std::uint32_t>(nc[a[0]]);
  at[a[1]] = static_cast<int>(index % static_cast<std::uint32_t>(nc[a[1]]));
  at[a[2]] = static_cast<int>(index / static_cast<std::uint32_t>(nc[a[1]]));
  return at;
}

std::vector<std::uint32_t> NeighbourList::cell_of(const ParticleStore& particles,
                                                  const Domain& domain) const {
  std::vector<std::uint32_t> cell(particles.size());
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const Vec3& x = particles.position[i];
    cell[i] = cell_index({cell_coordinate(0, x.x, domain), cell_coordinate(1, x.y, domain),
                          cell_coordinate(2, x.z, domain)});
  }
  return cell;
}

std::vector<NeighbourList::LiveContact> NeighbourList::touching_contacts() const {
  // Each thread collects an even share of the rows; the shares are joined in row order, so the
  // contacts come in the order one thread would find them.
  const auto rows = static_cast<std::uint32_t>(row_count());
  const int team = worth_threading(rows) ? omp_get_max_threads() : 1;
  std::vector<std::vector<LiveContact>> shares(static_cast<std::size_t>(team));
#pragma omp parallel num_threads(team)
  {
    const auto [first, last] = share_of_rows(rows, omp_get_thread_num(), omp_get_num_threads());
    std::vector<LiveContact>& mine = shares[static_cast<std::size_t>(omp_get_thread_num())];
    for (std::uint32_t i = first; i < last; ++i)
      for (std::uint32_t p = row_start[i]; p < row_start[i + 1]; ++p)
        if (touching[p]) mine.push_back({i, partner[p], history[p]});
  }
  std::vector<LiveContact> live;
  for (const auto& share : shares) live.insert(live.end(), share.begin(), share.end());
  return live;
}

std::vector<NeighbourList::LiveContact> NeighbourList::renumbered(
    std::vector<LiveContact> contacts, std::span<const std::uint32_t> order,
    std::size_t old_count) {
  if (order.empty()) return contacts;
  constexpr std::uint32_t dropped = ~std::uint32_t{0};
  std::vector<std::uint32_t> new_index(old_count, dropped);
  for (std::uint32_t k = 0; k < order.size(); ++k) new_index[order[k]] = k;
  std::size_t kept = 0;
  for (const LiveContact& c : contacts) {
    const std::uint32_t owner = new_index[c.owner], other = new_index[c.other];
    if (owner != dropped && other != dropped) contacts[kept++] = {owner, other, c.history};
  }
  contacts.resize(kept);
  return contacts;
}

void NeighbourList::refresh_owners() {
  owner.resize(partner.size());
  const auto rows = static_cast<std::int64_t>(row_count());
#pragma omp parallel for schedule(static) if (worth_threading(row_count()))
  for (std::int64_t i = 0; i < rows; ++i)
    std::fill(owner.begin() + row_start[i], owner.begin() + row_start[i + 1],
              static_cast<std::uint32_t>(i));
}

// Each live history goes back on its pair, once the rows are built: in the row of its owner, or of
// the other particle where the pair changed owner. A row holds a few pairs, so a scan finds it.
void NeighbourList::put_back(const std::vector<LiveContact>& carried) {
  const auto pair_in_row = [&](std::uint32_t row, std::uint32_t other) {
    const auto first = partner.begin() + row_start[row],
               last = partner.begin() + row_start[row + 1];
    const auto found = std::find(first, last, other);
    return found == last ? std::optional<std::size_t>{}
                         : static_cast<std::size_t>(found - partner.begin());
  };
  // Each contact goes to a pair of its own, so the contacts are put back side by side.
  const auto count = static_cast<std::int64_t>(carried.size());
#pragma omp parallel for schedule(static) if (worth_threading(row_count()))
  for (std::int64_t n = 0; n < count; ++n) {
    const LiveContact& c = carried[static_cast<std::size_t>(n)];
    if (const auto k = pair_in_row(c.owner, c.other)) {
      touching[*k] = 1;
      history[*k] = c.history;
    } else if (const auto flipped = pair_in_row(c.other, c.owner)) {
      // The pair changed owner. The sliding spring is a displacement of i relative to j and
      // changes sign; the rolling spring follows v_r = R* n x (w_i - w_j), which is the same
      // seen from either side, and is kept.
      touching[*flipped] = 1;
      history[*flipped] = {-c.history.tangential_spring, c.history.rolling_spring};
    }
  }
}

std::vector<std::uint32_t> NeighbourList::build(ParticleStore& particles, const Domain& domain,
                                                const NeighbourSettings& settings,
                                                const std::vector<std::uint32_t>* keep,
                                                std::optional<std::vector<LiveContact>> live) {
  for (auto& p : particles.position) p = domain.wrapped(p);
  std::vector<std::uint32_t> order;
  std::vector<LiveContact> carried;
  if (keep) {
    order = *keep;
    carried = renumbered(live ? std::move(*live) : touching_contacts(), order, particles.size());
    particles.permute(order);
  }
  const std::size_t n = particles.size();
  setup_grid(domain, cell_size_for(particles.largest_radius(), settings), particles.position);
  std::vector<std::uint32_t> cell = cell_of(particles, domain);
  const std::size_t cell_count =
      static_cast<std::size_t>(cells_per_axis_[0]) * cells_per_axis_[1] * cells_per_axis_[2];
  std::vector<std::uint32_t> start, members;
  bucket_by_cell(cell, cell_count, start, members);

  // Re-sorting by cell keeps neighbours close in memory; `members` is already that order.
  const bool resort =
      !keep && settings.resort_every_builds > 0 && builds_ % settings.resort_every_builds == 0;
  if (resort) order = members;
  if (!keep) carried = renumbered(live ? std::move(*live) : touching_contacts(), order, n);
  if (resort) {
    particles.permute(order);
    apply_permutation(cell, order);
    bucket_by_cell(cell, cell_count, start, members);
  }

  row_start.assign(n + 1, 0);
  const auto stencil = forward_stencil(axes_by_stride_);
  // The bound (widened by far more than its rounding) turns away most candidates before the exact
  // reach is computed: the same list, built faster.
  const ReachBound reach_bound(settings);
  // The arrays in locals: through the store, each push_back (which may alias anything) made the
  // loop load their data pointers again for every candidate.
  const Vec3* const position = particles.position.data();
  const double* const radius = particles.radius.data();
  const auto add_if_near = [&](std::uint32_t i, std::uint32_t j, std::uint8_t code,
                               BuildScratch::Rows& rows) {
    const Vec3 d = position[j] + shifts_[code] - position[i];
    const double ri = radius[i], rj = radius[j];
    const double distance_squared = norm_squared(d);
    const double bound = reach_bound(ri, rj) + settings.skin;
    if (distance_squared >= (1.0 + 1e-9) * bound * bound) return;
    const double reach = ri + rj + settings.cutoff_relative * ri * rj / (ri + rj) +
                         settings.cutoff_absolute + settings.skin;
    if (distance_squared >= reach * reach) return;
    rows.partner.push_back(j);
    rows.image.push_back(code);
  };
  CellOrdered& cells = scratch_.cells;
  cells.fill(members, particles);
  std::uint32_t largest_cell = 0;
  for (std::size_t c = 0; c < cell_count; ++c)
    largest_cell = std::max(largest_cell, start[c + 1] - start[c]);
  // The candidates in cell order from position `begin` to `end`, seen through periodic image
  // `code`; in the home cell only those after i (each pair once).
  const auto add_near_in = [&](std::uint32_t i, std::uint32_t begin, std::uint32_t end,
                               std::uint8_t code, bool home, std::uint32_t* hits,
                               BuildScratch::Rows& rows) {
    const CandidateTest test{position[i] - shifts_[code], radius[i], reach_bound, settings.skin};
    const std::uint32_t found = near_candidates(cells, begin, end, test, hits);
    for (std::uint32_t h = 0; h < found; ++h) {
      const std::uint32_t j = members[hits[h]];
      if (!home || j > i) add_if_near(i, j, code, rows);
    }
  };
  std::vector<std::uint32_t>& row_end = scratch_.row_end;
  row_end.resize(n);
  const auto search_rows = [&](std::uint32_t first, std::uint32_t last, BuildScratch::Rows& rows) {
    std::vector<std::uint32_t> hits(stencil.size() * largest_cell);
    ForwardRuns runs;
    std::uint32_t runs_of = ~std::uint32_t{0};  // the home cell `runs` are of
    for (std::uint32_t i = first; i < last; ++i) {
      const std::uint32_t c = cell[i];
      // Particles in cell order share their home cell with the rows before them.
      if (c != runs_of) runs = forward_runs(c, stencil, domain);
      runs_of = c;
      add_near_in(i, start[c], start[c + 1], image_code(0, 0, 0), true, hits.data(), rows);
      for (std::size_t r = 0; r < runs.count; ++r) {
        const CellRun& run = runs.run[r];
        add_near_in(i, start[run.first_cell], start[run.last_cell + 1], run.image, false,
                    hits.data(), rows);
      }
      row_end[i] = static_cast<std::uint32_t>(rows.partner.size());
    }
  };
  // Each thread searches an even share of the rows; the shares are joined in row order, so the
  // list is the same whatever the number of threads. Each thread then puts its share in place,
  // with its pairs' fresh flags and history: the list's largest arrays are written side by side.
  const int team = worth_threading(n) ? omp_get_max_threads() : 1;
  std::vector<BuildScratch::Rows>& shares = scratch_.shares;
  shares.resize(static_cast<std::size_t>(team));
  for (BuildScratch::Rows& rows : shares) {
    rows.partner.clear();
    rows.image.clear();
  }
  const auto rows_of = [&](int t) { return share_of_rows(static_cast<std::uint32_t>(n), t, team); };
  std::vector<std::uint32_t> share_start(static_cast<std::size_t>(team) + 1, 0);
#pragma omp parallel num_threads(team)
  {
    const int t = omp_get_thread_num();
    const auto [first, last] = rows_of(t);
    const BuildScratch::Rows& rows = shares[static_cast<std::size_t>(t)];
    search_rows(first, last, shares[static_cast<std::size_t>(t)]);
#pragma omp barrier
#pragma omp single
    {
      for (std::size_t k = 0; k < shares.size(); ++k)
        share_start[k + 1] = share_start[k] + static_cast<std::uint32_t>(shares[k].partner.size());
      const std::size_t pairs = share_start.back();
      partner.resize(pairs);
      image.resize(pairs);
      touching.resize(pairs);
      history.resize(pairs);
    }
    const std::uint32_t offset = share_start[static_cast<std::size_t>(t)];
    for (std::uint32_t i = first; i < last; ++i) row_start[i + 1] = offset + row_end[i];
    std::copy(rows.partner.begin(), rows.partner.end(), partner.begin() + offset);
    std::copy(rows.image.begin(), rows.image.end(), image.begin() + offset);
    std::fill_n(touching.begin() + offset, rows.partner.size(), std::uint8_t{0});
    std::fill_n(history.begin() + offset, rows.partner.size(), ContactHistory{});
  }
  put_back(carried);
  position_at_build_ = particles.position;
  refresh_owners();
  ++builds_;
  return order;
}

bool NeighbourList::indexes_valid_for(std::size_t n) const {
  return row_start.size() == n + 1 && position_at_build_.size() == n &&
         std::all_of(partner.begin(), partner.end(), [n](std::uint32_t j) { return j < n; }) &&
         std::all_of(image.begin(), image.end(), [](std::uint8_t code) { return code < 27; });
}

void NeighbourList::save(BinaryWriter& out) const {
  out.array(row_start);
  out.array(partner);
  out.array(image);
  out.array(touching);
  out.array(history);
  out.value(cells_per_axis_);
  out.value(inverse_cell_size_);
  out.value(shifts_);
  out.array(position_at_build_);
  out.value(builds_);
}

void NeighbourList::load(BinaryReader& in) {
  in.array(row_start);
  in.array(partner);
  in.array(image);
  in.array(touching);
  in.array(history);
  in.value(cells_per_axis_);
  in.value(inverse_cell_size_);
  in.value(shifts_);
  in.array(position_at_build_);
  in.value(builds_);
  if (row_start.empty() || row_start.front() != 0 ||
      !std::is_sorted(row_start.begin(), row_start.end()) || partner.size() != row_start.back() ||
      image.size() != partner.size() || touching.size() != partner.size() ||
      history.size() != partner.size())
    throw Error(in.source() + ": inconsistent neighbour list");
}

}  // namespace spreadsim::dem
