#pragma once
// Linked-cell grid plus Verlet half list with a skin. Each pair is stored once, under its owner
// row; contact history lives beside the pair and moves with it when the list is rebuilt.
#include <array>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "core/binary_archive.hpp"
#include "dem/cell_ordered.hpp"
#include "dem/contact_law.hpp"
#include "dem/domain.hpp"
#include "dem/particles.hpp"

namespace spreadsim::dem {

struct NeighbourSettings {
  double skin = 10e-6;           // [m]; rebuild when any particle moved more than skin / 2
  double cutoff_relative = 0.0;  // pair reach: R_i + R_j + cutoff_relative R* + cutoff_absolute
  double cutoff_absolute = 0.0;
  int resort_every_builds = 20;  // re-sort particles by cell every this many builds (0: never)
};

// A cheap bound on a pair's reach, R_i + R_j + cutoff_relative R* + cutoff_absolute with
// R* <= (R_i + R_j) / 4: without a division, it rejects most pairs out of reach (in the force
// loop before any square root, in the list build before the exact reach).
struct ReachBound {
  double factor, extra;
  explicit ReachBound(const NeighbourSettings& reach)
      : factor(1.0 + 0.25 * reach.cutoff_relative), extra(reach.cutoff_absolute) {}
  double operator()(double radius_i, double radius_j) const {
    return (radius_i + radius_j) * factor + extra;
  }
};

// Edge of a grid cell: the largest pair reach plus the skin, so all partners sit in adjacent cells.
inline double cell_size_for(double largest_radius, const NeighbourSettings& s) {
  // R* of two largest particles is R_max / 2.
  return 2.0 * largest_radius + s.cutoff_relative * 0.5 * largest_radius + s.cutoff_absolute +
         s.skin;
}

class NeighbourList {
 public:
  // Rows are compressed: pairs of row i are [row_start[i], row_start[i + 1]).
  std::vector<std::uint32_t> row_start;
  std::vector<std::uint32_t> partner;
  std::vector<std::uint8_t> image;     // index into image_shift(): the periodic image of partner
  std::vector<std::uint8_t> touching;  // 1 while the pair overlaps (its history is live)
  std::vector<ContactHistory> history;
  // The row each pair belongs to, so that a loop can run over pairs without a loop over rows
  // (whose few, varying pairs each would cost a mispredicted branch).
  std::vector<std::uint32_t> owner;

  std::size_t pair_count() const { return partner.size(); }
  std::size_t row_count() const { return row_start.empty() ? 0 : row_start.size() - 1; }
  const Vec3& image_shift(std::uint8_t code) const { return shifts_[code]; }
  // Centre of partner j (its periodic image `code`) minus centre of owner i; of pair k's.
  Vec3 offset(std::uint32_t i, std::uint32_t j, std::uint8_t code,
              const std::vector<Vec3>& position) const {
    return position[j] + shifts_[code] - position[i];
  }
  Vec3 offset(std::size_t k, const std::vector<Vec3>& position) const {
    return offset(owner[k], partner[k], image[k], position);
  }
  // Whether every index the list holds is valid for n particles (a loaded list).
  bool indexes_valid_for(std::size_t n) const;

  // A touching pair's particles (the pair's owner first) and its history.
  struct LiveContact {
    std::uint32_t owner, other;
    ContactHistory history;
  };

  // Rebuilds the list for the particles' current positions. Wraps periodic positions, re-sorts
  // particles by cell when due (returning the order applied, else empty), and carries the
  // history of touching pairs over to the new list. With `keep`, only those particles stay (in
  // that order, which is returned) and the contacts of the others are dropped; such a build does
  // not also re-sort. The touching pairs are this list's, unless `live` gives them (in the order
  // of this list's pairs, as a scan of it would find them), taken over rather than copied.
  std::vector<std::uint32_t> build(ParticleStore& particles, const Domain& domain,
                                   const NeighbourSettings& settings,
                                   const std::vector<std::uint32_t>* keep = nullptr,
                                   std::optional<std::vector<LiveContact>> live = std::nullopt);
  // Recomputes `owner` from `row_start` (done by build; needed after load).
  void refresh_owners();
  // Whether the list was built for n particles, and the positions it was built for: a particle
  // that has moved more than half the skin (squared: move_limit_squared) since then asks for a
  // rebuild, as does a list built for another number of particles.
  bool built_for(std::size_t n) const { return position_at_build_.size() == n; }
  const std::vector<Vec3>& positions_at_build() const { return position_at_build_; }
  static double move_limit_squared(double skin) { return 0.25 * skin * skin; }
  std::int64_t builds() const { return builds_; }
  // The whole list, bit for bit (checkpoints).
  void save(BinaryWriter& out) const;
  void load(BinaryReader& in);

 private:
  // This list's touching pairs, in pair order.
  std::vector<LiveContact> touching_contacts() const;
  // Contacts renumbered by `order` (new k <- old order[k]; empty: unchanged); contacts of
  // particles the order leaves out are dropped.
  static std::vector<LiveContact> renumbered(std::vector<LiveContact> contacts,
                                             std::span<const std::uint32_t> order,
                                             std::size_t old_count);
  void put_back(const std::vector<LiveContact>& carried);
  void setup_grid(const Domain& domain, double cell_size, const std::vector<Vec3>& positions);
  void order_axes_by_span(const Domain& domain, const std::vector<Vec3>& positions);
  int cell_coordinate(int axis, double x, const Domain& domain) const;
  std::uint32_t cell_index(const std::array<int, 3>& at) const;
  std::array<int, 3> cell_coordinates(std::uint32_t index) const;
  // The cell at `offset` from cell `home` and the periodic image it is seen through; none when
  // the offset leaves the grid across a side that is not periodic.
  std::optional<std::pair<std::uint32_t, std::uint8_t>> neighbour_cell(
      const std::array<int, 3>& home, const std::array<int, 3>& offset, const Domain& domain) const;
  std::vector<std::uint32_t> cell_of(const ParticleStore& particles, const Domain& domain) const;
  // Cells first_cell to last_cell, consecutive in the cell index, seen through one periodic image.
  struct CellRun {
    std::uint32_t first_cell, last_cell;
    std::uint8_t image;
  };
  struct ForwardRuns {
    std::array<CellRun, 13> run;
    std::size_t count = 0;
  };
  // The cells of `stencil` (the 13 ahead) around cell `home`, in the stencil's order, as runs.
  ForwardRuns forward_runs(std::uint32_t home, const std::array<std::array<int, 3>, 13>& stencil,
                           const Domain& domain) const;

  // What a build works in, kept from build to build so that its memory is not taken anew (and
  // faulted in) each time; not part of the list's state.
  struct BuildScratch {
    struct Rows {  // a thread's share of the rows: row i ends at row_end[i] of its pairs
      std::vector<std::uint32_t> partner;
      std::vector<std::uint8_t> image;
    };
    CellOrdered cells;
    std::vector<Rows> shares;
    std::vector<std::uint32_t> row_end;
  };
  BuildScratch scratch_;

  std::array<int, 3> cells_per_axis_{1, 1, 1};
  std::array<int, 3> axes_by_stride_{0, 1, 2};  // in the cell index, from fastest to slowest
  std::array<double, 3> inverse_cell_size_{1, 1, 1};
  std::array<Vec3, 27> shifts_{};
  std::vector<Vec3> position_at_build_;
  std::int64_t builds_ = 0;
};

}  // namespace spreadsim::dem
