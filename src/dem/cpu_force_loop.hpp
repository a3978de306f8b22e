#pragma once
// The CPU backend: how the forces of a World are computed on this machine's cores. It owns the
// schedule: the neighbour list and its close-pair sets, the split of the rows over threads and
// the pass after their barrier, the candidate lists of walls and bodies, the batches that put
// contacts on SIMD lanes, prefetching, and the half kicks and drift fused into its passes. The
// physics of one contact and one particle step comes from dem/kernels/, as it would on a device.
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "core/binary_archive.hpp"
#include "dem/body_candidates.hpp"
#include "dem/close_pairs.hpp"
#include "dem/contact_law.hpp"
#include "dem/drift_frame.hpp"
#include "dem/kernels/verlet.hpp"
#include "dem/neighbour_list.hpp"
#include "dem/pair_batch.hpp"
#include "dem/threading.hpp"
#include "dem/velocity_verlet.hpp"
#include "dem/world.hpp"

namespace spreadsim::dem {

class CpuForceLoop {
 public:
  // Builds the neighbour list of `world` (which must outlive the loop) and its first forces.
  explicit CpuForceLoop(World& world);

  // `kicks` half kicks (2: the closing one of the last step, then the opening one), the drift and
  // the tests whether the neighbour list and the close pairs must be made again.
  Moved kick_and_drift(int kicks);
  // The neighbour list made again (removing the particles outside the keep regions).
  void rebuild();
  void note_moved_beyond_margin() { close_pairs_.some_moved = true; }
  // Forces and torques on every particle and body; with close_step, each particle then gets the
  // closing half kick of the step from the thread that added its deferred loads.
  void compute_forces(bool close_step = false);

  // The loop's part of a checkpoint: the neighbour list with the pairs' contact history, the
  // rows' estimated work and the drift frame (nothing that depends on the thread count).
  void save(BinaryWriter& out) const;
  // Reads what save wrote in checkpoint format `format` (from 5 on with the drift frame, from 4 on
  // with the rows' work; before, the thread ranges); then, once the world is restored, resume()
  // splits the rows.
  void restore(BinaryReader& in, std::uint64_t format);
  void resume();

  const NeighbourList& neighbours() const { return neighbours_; }
  // Elastic energy stored in the normal springs of all overlapping pairs and wall contacts.
  double elastic_energy() const;
  std::size_t touching_pairs() const;
  // Per particle: how many other particles and boundaries it touches (saturating at 65,535).
  std::vector<std::uint16_t> contact_counts() const;
  // How many particles a boundary (plane walls first, then bodies) checks at present (all of
  // them without candidate lists).
  std::size_t candidate_count(std::size_t boundary) const;
  // How many listed pairs the force loop reads at present.
  std::size_t close_pair_count() const;
  const ClosePairs& close_pairs() const { return close_pairs_; }
  std::int64_t close_pair_refreshes() const { return close_pair_refreshes_; }
  std::int64_t close_pair_refreshes_near_moved() const { return close_pair_refreshes_near_moved_; }
  // Wall time spent in rebuild() by this loop (the sets made from the whole list afterwards are
  // part of the next forces).
  double rebuild_seconds() const { return rebuild_seconds_; }

 private:
  template <typename Normal>
  double elastic_energy() const;
  bool within_reach(std::size_t k, double extra) const;
  bool within_reach(std::size_t k, const Vec3& at_i, const Vec3& at_j, double extra) const;
  std::vector<std::uint8_t> pairs_within_reach() const;  // within_reach(k, 0) of every pair
  // Per body, per particle: 1 where the particle is the body's candidate.
  using CandidateFlags = std::vector<std::vector<std::uint8_t>>;
  std::vector<double> estimated_row_costs(const std::vector<std::uint8_t>& within,
                                          const CandidateFlags& near_bodies) const;
  // Estimates each row's work for the list just built and splits the rows over this run's
  // threads by it (see work_split.hpp); a restore splits by the saved estimate.
  void balance_ranges(const CandidateFlags& near_bodies);
  void split_ranges();  // by row_costs_
  void plan_closing_pass(const std::vector<std::uint8_t>& within);
  ClosePair close_pair(std::uint32_t k) const;  // listed pair k's entry of a set
  void refresh_close_pairs(int range, std::uint32_t row_begin, std::uint32_t row_end);
  void find_moved_particles();
  std::span<const std::uint32_t> moved_in_rows(std::uint32_t row_begin,
                                               std::uint32_t row_end) const;
  std::vector<std::uint32_t> pairs_of_moved_particles(std::uint32_t row_begin,
                                                      std::uint32_t row_end) const;
  bool references_within_margin(std::uint32_t k, const Vec3& shift) const;
  void refresh_close_pairs_near_moved(int range, std::uint32_t row_begin, std::uint32_t row_end);
  void insert_close_pairs(const std::vector<std::uint32_t>& entering, std::vector<ClosePair>& close,
                          std::vector<ContactHistory>& history) const;
  void take_references_of_moved_particles();
  // Writes the history of the range's close pairs that touch back into `list` (the neighbour
  // list, or a copy of it for a checkpoint).
  void return_history(int range, NeighbourList& list) const;
  // Calls f(pair, history) for each of the range's close pairs that the list marks touching, in
  // the set's order.
  template <typename F>
  void for_each_touching_close_pair(int range, F f) const {
    const std::vector<ClosePair>& close = close_pairs_.per_range[range];
    const std::vector<ContactHistory>& history = close_pairs_.history[range];
    for (std::size_t s = 0; s < close.size(); ++s)
      if (neighbours_.touching[close[s].index]) f(close[s], history[s]);
  }
  void return_history(NeighbourList& list) const;  // every range's
  // The close pairs that touch, in the list's pair order, with their history.
  std::vector<NeighbourList::LiveContact> live_contacts_of_sets() const;
  template <typename Law>
  void pair_forces(int range, std::uint32_t row_begin, std::uint32_t row_end);
  // The arrays the pair loop reads and writes, as plain pointers held in locals. The loop stores
  // bytes (the touching flags), and a byte store may alias any object, so through the members
  // every array's pointer would be loaded again at every pair (bench/README.md).
  struct PairLoopArrays {
    const Vec3* position;
    const Vec3* velocity;
    const Vec3* angular_velocity;
    const double* radius;
    Vec3* force;
    Vec3* torque;
    const Vec3* image_shift;
    std::uint8_t* touching;
    const ClosePair* close;             // the range's close pairs
    ContactHistory* history;            // and their history
    const double* surface_energy_root;  // null when every particle's surface energy is the law's
  };
  PairLoopArrays pair_loop_arrays(int range);
  // Takes the arrays by value, so that they stay in registers here too.
  template <typename Law>
  void apply_batch(PairBatch& batch, PairLoopArrays arrays, int range, std::uint32_t row_begin,
                   std::uint32_t row_end);
  template <typename Law>
  void wall_forces(int range, long begin, long end);
  // A body's contacts on the lanes: where each touches the body (contact point - reference, for
  // the body's torque) and the body's load.
  struct BodyBatchLoad {
    Vec3 lever[PairBatch::capacity];
    BodyLoad* load;
  };
  template <typename Law>
  void apply_wall_batch(PairBatch& batch, std::size_t boundary, BodyBatchLoad* body = nullptr);
  template <typename Law>
  void mesh_forces(int range, long begin, long end);
  template <typename Law, typename Shape>
  void body_forces(std::size_t m, const Shape& shape, const motion::BodyState& state,
                   BodyCandidates& candidates, BodyLoad& load);
  template <typename Law>
  const BodyCandidates& plane_candidates(int range, std::size_t w, const Vec3& wall_point,
                                         long begin, long end);
  template <typename Law, typename Shape>
  BodyCandidates& candidates(int range, std::size_t m, const Shape& shape,
                             const motion::BodyState& now, long begin, long end);
  template <typename Shape>
  double depth_behind(const Shape& shape) const;
  template <typename Shape>
  bool near_body(std::size_t m, const Shape& shape, const motion::BodyState& now, const Vec3& at,
                 double margin) const;
  template <typename Law>
  double candidate_margin(std::size_t i, std::size_t boundary) const;
  template <typename Law>
  CandidateFlags body_candidates_at_build() const;
  void take_body_candidates(const CandidateFlags& near);
  void size_boundary_candidates();  // a list per range, plane wall and body
  template <typename Keep>
  void fill_candidates(BodyCandidates& c, std::size_t boundary, const motion::BodyState& now,
                       long begin, long end, Keep keep);
  template <typename Law, typename Near>
  BodyCandidates& candidates_near(int range, std::size_t boundary, const motion::BodyState& now,
                                  double lever, long begin, long end, Near near);
  template <typename Law>
  void wall_contact(std::size_t i, const ContactGeometry& geometry, const ContactMotion& motion,
                    std::size_t boundary, const ContactParameters& params, ContactResult& result);
  void apply_deferred_loads(long begin, long end);
  std::pair<long, long> particle_share(int thread, int team) const;
  std::pair<long, long> deferred_load_range(int thread, int team) const;
  void sum_mesh_loads();
  // Squared distance from its close-pair position beyond which a particle may have moved half the
  // skin since the neighbour build.
  double squared_drift_needing_a_test() const;
  // What a kick reads and writes, in locals: through the members, each velocity store could alias
  // gravity (doubles in the settings), which would then be loaded again for every particle.
  struct Kick {
    const double* inverse_mass;
    const double* inverse_inertia;
    const Vec3* force;
    const Vec3* torque;
    Vec3* velocity;
    Vec3* angular_velocity;
    Vec3 gravity;
    double half_step;
    // Applies the half kick `times` times in a row, as that many separate kicks would (the same
    // sums), and returns the new velocity. The values stay in registers: through the pointers,
    // which could alias, every kick re-read what the last had stored.
    Vec3 operator()(long i, int times = 1) const {
      const Vec3 t = torque[i];
      Vec3 v = velocity[i], w = angular_velocity[i];
      half_kicks(v, w, force[i], t, inverse_mass[i], inverse_inertia[i], gravity, half_step, times);
      velocity[i] = v;
      angular_velocity[i] = w;
      return v;
    }
  };
  Kick half_kick();

  World& world_;
  AnyContactLaw law_;
  NeighbourList neighbours_;
  // The frame the drift since the build is measured in, chosen at each build (drift_frame.hpp).
  DriftFrame frame_;
  // Each row's estimated force work at the last rebuild (see work_split.hpp), kept with the list
  // in a checkpoint: a restart on as many threads splits the rows, and so sums, as the run did.
  std::vector<double> row_costs_;
  // Rows [range_bounds_[r], range_bounds_[r + 1]) are range r's: one per thread, split from
  // row_costs_ at each rebuild and restore.
  std::vector<std::uint32_t> range_bounds_;
  // The ranges a checkpoint of format 3 or older saved (it has no row costs), until resume().
  std::vector<std::uint32_t> saved_range_bounds_;
  // Where each thread's part of the pass after the barrier begins (see plan_closing_pass).
  std::vector<std::uint32_t> closing_bounds_;
  ClosePairs close_pairs_;
  std::vector<OwnCacheLines<std::vector<BodyLoad>>> range_mesh_loads_;
  std::vector<double> body_levers_;  // rotation_lever of each body
  // Per range, per plane wall then body.
  std::vector<OwnCacheLines<std::vector<BodyCandidates>>> boundary_candidates_;
  // Pair loads on particles outside the row range that computed them, per range.
  struct DeferredLoad {
    std::uint32_t particle;
    Vec3 force, torque;
  };
  std::vector<OwnCacheLines<std::vector<DeferredLoad>>> deferred_loads_;
  std::int64_t close_pair_refreshes_ = 0;
  std::int64_t close_pair_refreshes_near_moved_ = 0;
  double rebuild_seconds_ = 0.0;
};

static_assert(ForceBackend<CpuForceLoop>);

}  // namespace spreadsim::dem
