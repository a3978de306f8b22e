#pragma once
// The engine facade: particles, walls, the chosen contact law and the velocity-Verlet loop.
// It holds state and advances it; it writes no files.
#include <cstdint>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "dem/body_candidates.hpp"
#include "dem/close_pairs.hpp"
#include "dem/contact_law.hpp"
#include "dem/domain.hpp"
#include "dem/kernels/verlet.hpp"
#include "dem/material.hpp"
#include "dem/mesh_wall.hpp"
#include "dem/neighbour_list.hpp"
#include "dem/pair_batch.hpp"
#include "dem/particles.hpp"
#include "dem/plane_wall.hpp"

namespace spreadsim::dem {

struct SimulationSettings {
  Domain domain;
  Vec3 gravity{0.0, 0.0, -9.81};
  Material material;
  double time_step = 0.0;  // <= 0: the default step from the smallest particle
  bool allow_unstable_time_step = false;
  NeighbourSettings neighbours;
  // Particles whose centre lies in none of these boxes are removed at the next neighbour
  // rebuild (powder falling off the end of the bed). Empty: keep every particle.
  std::vector<Bounds> keep_regions;
  // Plane walls and bodies check only the particles that can reach them (dem/body_candidates.hpp).
  // Off, each checks every particle at every step: the same results, for comparison.
  bool candidate_lists = true;
  // The force loop looks only at the pairs that can come within reach soon (dem/close_pairs.hpp).
  // Off, it looks at every listed pair at every step: the same results, for comparison.
  bool close_pair_sets = true;
};

struct StepCounters {
  std::int64_t steps = 0;
  std::int64_t neighbour_builds = 0;
  std::int64_t particles_removed = 0;
};

// A particle whose state is not finite or whose speed passed a limit: the run has gone unstable.
struct Instability {
  std::int64_t particle_id = 0;
  Vec3 position;
  double speed_m_s = 0.0;
};

// The neighbour settings with the pair reach of the material's contact law filled in.
NeighbourSettings with_reach_of(const Material& material, NeighbourSettings settings);
// The shortest periodic length a run allows: three cells of the grid of particles up to
// `largest_radius` (a pair's partners must lie in the neighbouring cells, once each).
double shortest_periodic_length(const Material& material, const NeighbourSettings& settings,
                                double largest_radius);

class Simulation {
 public:
  // Validates the time step (an error names the user's step and the stable one) and builds the
  // neighbour list and the first forces.
  Simulation(SimulationSettings settings, ParticleStore particles, std::vector<PlaneWall> walls,
             std::vector<MeshWall> meshes = {});

  void step() { run(1); }
  void run(std::int64_t steps);

  const ParticleStore& particles() const { return particles_; }
  ParticleStore& particles() { return particles_; }
  const std::vector<PlaneWall>& walls() const { return walls_; }
  const std::vector<MeshWall>& meshes() const { return meshes_; }
  // Force and torque the particles exert on each mesh body (same order as meshes()).
  const std::vector<BodyLoad>& mesh_loads() const { return mesh_loads_; }
  // The state of each body's driven axis (same order as meshes(); at rest for a body without).
  const std::vector<DrivenAxisState>& driven_states() const { return driven_states_; }
  const NeighbourList& neighbours() const { return neighbours_; }
  const SimulationSettings& settings() const { return settings_; }
  double time() const { return time_; }
  double time_step() const { return time_step_; }
  double stable_time_step() const;
  StepCounters counters() const { return {steps_, neighbours_.builds(), removed_}; }

  // The first particle (by index) with a non-finite position or velocity or a speed above
  // `speed_limit_m_s`, if any.
  std::optional<Instability> find_instability(double speed_limit_m_s) const;

  // The complete dynamic state, bit for bit, for checkpoints. Restoring into a Simulation built
  // from the same scenario continues the saved run exactly (same thread count).
  void save_state(BinaryWriter& out) const;
  void restore_state(BinaryReader& in);

  // Elastic energy stored in the normal springs of all overlapping pairs and wall contacts.
  double elastic_energy() const;
  std::size_t touching_pairs() const;
  // Per particle: how many other particles and boundaries it touches (saturating at 65,535).
  std::vector<std::uint16_t> contact_counts() const;
  // How many particles a boundary (plane walls first, then bodies) checks at present (all of
  // them without candidate lists).
  std::size_t candidate_count(std::size_t boundary) const;
  // How many listed pairs the force loop reads at present, and how often that set was made.
  std::size_t close_pair_count() const;
  const ClosePairs& close_pairs() const { return close_pairs_; }
  // From every listed pair (after each rebuild or restore) and near the particles that moved.
  std::int64_t close_pair_refreshes() const { return close_pair_refreshes_; }
  std::int64_t close_pair_refreshes_near_moved() const { return close_pair_refreshes_near_moved_; }

 private:
  void assign_surface_energies();  // each particle's, from its id, when the material scatters them
  // Indices of the particles inside the keep regions (empty when there are none: keep all).
  std::vector<std::uint32_t> particles_to_keep() const;
  void rebuild_neighbours();
  bool within_reach(std::size_t k, double extra) const;
  bool within_reach(std::size_t k, const Vec3& at_i, const Vec3& at_j, double extra) const;
  std::vector<std::uint8_t> pairs_within_reach() const;  // within_reach(k, 0) of every pair
  std::vector<double> estimated_row_costs(const std::vector<std::uint8_t>& within) const;
  // Splits the rows over this run's threads by their estimated work (see work_split.hpp).
  void balance_ranges();
  void plan_closing_pass(const std::vector<std::uint8_t>& within);
  // Forces and torques on every particle; with close_step, each particle then gets the closing
  // half kick of the step from the thread that added its deferred loads.
  void compute_forces(bool close_step = false);
  ClosePair close_pair(std::uint32_t k) const;  // listed pair k's entry of a set
  void refresh_close_pairs(int range, std::uint32_t row_begin, std::uint32_t row_end);
  void find_moved_particles();
  std::span<const std::uint32_t> moved_in_rows(std::uint32_t row_begin,
                                               std::uint32_t row_end) const;
  std::vector<std::uint32_t> pairs_of_moved_particles(std::uint32_t row_begin,
                                                      std::uint32_t row_end) const;
  bool references_within_margin(std::uint32_t k) const;
  void refresh_close_pairs_near_moved(int range, std::uint32_t row_begin, std::uint32_t row_end);
  void insert_close_pairs(const std::vector<std::uint32_t>& entering, std::vector<ClosePair>& close,
                          std::vector<ContactHistory>& history) const;
  void take_references_of_moved_particles();
  // Writes the history of the range's close pairs that touch back into `list` (the neighbour
  // list, or a copy of it for a checkpoint).
  void return_history(int range, NeighbourList& list) const;
  void return_history(NeighbourList& list) const;  // every range's
  template <typename Normal>
  double elastic_energy() const;
  template <typename Law>
  void pair_forces(int range, std::uint32_t row_begin, std::uint32_t row_end);
  // The arrays the pair loop reads and writes, as plain pointers held in locals. The loop stores
  // bytes (the touching flags), and a byte store may alias any object, so through the members
  // every array's pointer would be loaded again at every pair (on the pile 6 to 10 % of a step).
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
                   const std::vector<std::uint32_t>& particles, BodyLoad& load);
  template <typename Law>
  const BodyCandidates& plane_candidates(int range, std::size_t w, const Vec3& wall_point,
                                         long begin, long end);
  template <typename Law, typename Shape>
  const BodyCandidates& candidates(int range, std::size_t m, const Shape& shape,
                                   const motion::BodyState& now, long begin, long end);
  template <typename Law, typename Near>
  const BodyCandidates& candidates_near(int range, std::size_t boundary,
                                        const motion::BodyState& now, double lever, long begin,
                                        long end, Near near);
  template <typename Law>
  void wall_contact(std::size_t i, const ContactGeometry& geometry, const ContactMotion& motion,
                    std::size_t boundary, const ContactParameters& params, ContactResult& result);
  void apply_deferred_loads(long begin, long end);
  std::pair<long, long> particle_share(int thread, int team) const;
  std::pair<long, long> deferred_load_range(int thread, int team) const;
  void sum_mesh_loads();
  // One half of a step of the bodies' driven axes (dem/driven_axis.hpp: open_axis_step or
  // close_axis_step) from the step's start `time_s`, with the loads at hand.
  using AxisHalfStep = void (*)(const DrivenAxis&, DrivenAxisState&, double, double, double);
  void move_driven_axes(double time_s, AxisHalfStep half_step);
  // The axes' states of a checkpoint (`saved`: it holds them; else they are at rest), checked
  // against the bodies' axes.
  void restore_driven_axes(BinaryReader& in, bool saved);
  struct Moved {
    bool beyond_skin, beyond_margin;  // some particle, since the last rebuild and the last set
  };
  // `kicks` half kicks (2: the closing one of the last step, then the opening one), the drift and
  // the tests whether the neighbour list and the close pairs must be made again.
  Moved kick_and_drift(int kicks);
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

  SimulationSettings settings_;
  ParticleStore particles_;
  std::vector<PlaneWall> walls_;
  std::vector<MeshWall> meshes_;
  AnyContactLaw law_;
  ContactParameters pair_parameters_;
  std::vector<ContactParameters> wall_parameters_;  // plane walls, then mesh walls
  NeighbourList neighbours_;
  // Rows [range_bounds_[r], range_bounds_[r + 1]) are range r's: one per thread, redone at each
  // rebuild and saved with the state, so that a restart splits (and so sums) as the run did.
  std::vector<std::uint32_t> range_bounds_;
  // Where each thread's part of the pass after the barrier begins (see plan_closing_pass).
  std::vector<std::uint32_t> closing_bounds_;
  ClosePairs close_pairs_;
  // Per boundary (plane walls, then mesh walls) and particle: contact history, and whether live.
  std::vector<std::vector<ContactHistory>> wall_history_;
  std::vector<std::vector<std::uint8_t>> wall_touching_;
  std::vector<BodyLoad> mesh_loads_;
  std::vector<std::vector<BodyLoad>> range_mesh_loads_;
  std::vector<DrivenAxisState> driven_states_;  // per body
  std::vector<double> body_levers_;             // rotation_lever of each body
  std::vector<std::vector<BodyCandidates>>
      boundary_candidates_;  // per range, per plane wall then body
  // Pair loads on particles outside the row range that computed them, per range.
  struct DeferredLoad {
    std::uint32_t particle;
    Vec3 force, torque;
  };
  std::vector<std::vector<DeferredLoad>> deferred_loads_;
  double time_ = 0.0;
  double time_step_ = 0.0;
  std::int64_t steps_ = 0;
  std::int64_t removed_ = 0;
  std::int64_t close_pair_refreshes_ = 0;
  std::int64_t close_pair_refreshes_near_moved_ = 0;
};

}  // namespace spreadsim::dem
