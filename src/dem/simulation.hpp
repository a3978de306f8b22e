#pragma once
// The engine facade: a World (dem/world.hpp) advanced by velocity Verlet (dem/velocity_verlet.hpp)
// with the forces of a backend; Simulation is the one on the CPU (dem/cpu_force_loop.hpp). It
// holds state and advances it; it writes no files.
#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "core/binary_archive.hpp"
#include "dem/cpu_force_loop.hpp"
#include "dem/simulation_settings.hpp"
#include "dem/state_format.hpp"
#include "dem/world.hpp"

namespace spreadsim::dem {

struct StepCounters {
  std::int64_t steps = 0;
  std::int64_t neighbour_builds = 0;
  std::int64_t particles_removed = 0;
};

template <ForceBackend Backend>
class BasicSimulation {
 public:
  // Validates the time step (an error names the user's step and the stable one) and builds the
  // neighbour list and the first forces.
  BasicSimulation(SimulationSettings settings, ParticleStore particles,
                  std::vector<PlaneWall> walls, std::vector<MeshWall> meshes = {})
      : world_(std::make_unique<World>(std::move(settings), std::move(particles), std::move(walls),
                                       std::move(meshes))),
        backend_(*world_) {}

  void step() { run(1); }
  // Takes `steps` steps; returns their particle-steps (the particles present after each step).
  std::int64_t run(std::int64_t steps) { return VelocityVerlet::advance(*world_, backend_, steps); }

  const World& world() const { return *world_; }
  const Backend& backend() const { return backend_; }
  const ParticleStore& particles() const { return world_->particles; }
  ParticleStore& particles() { return world_->particles; }
  const std::vector<PlaneWall>& walls() const { return world_->walls; }
  const std::vector<MeshWall>& meshes() const { return world_->meshes; }
  // Force and torque the particles exert on each mesh body (same order as meshes()).
  const std::vector<BodyLoad>& mesh_loads() const { return world_->mesh_loads; }
  // The state of each body's driven axis (same order as meshes(); at rest for a body without).
  const std::vector<DrivenAxisState>& driven_states() const { return world_->driven_states; }
  const NeighbourList& neighbours() const { return backend_.neighbours(); }
  const SimulationSettings& settings() const { return world_->settings; }
  double time() const { return world_->time; }
  double time_step() const { return world_->time_step; }
  double stable_time_step() const { return world_->stable_time_step(); }
  StepCounters counters() const {
    return {world_->steps, backend_.neighbours().builds(), world_->removed};
  }

  // The first particle (by index) with a non-finite position or velocity or a speed above
  // `speed_limit_m_s`, if any.
  std::optional<Instability> find_instability(double speed_limit_m_s) const {
    return world_->find_instability(speed_limit_m_s);
  }

  // The complete dynamic state, bit for bit, for checkpoints: the world and the loop's neighbour
  // list, nothing that depends on the thread count. Restoring into a Simulation built from the
  // same scenario continues the saved run exactly on as many threads, and on another number of
  // threads continues it with that count's sums.
  void save_state(BinaryWriter& out) const {
    out.value(kStateFormat);
    world_->save_particles(out);
    backend_.save(out);
    world_->save_boundaries(out);
  }
  void restore_state(BinaryReader& in) {
    const auto format = in.value<std::uint64_t>();
    check_state_format(in, format);
    world_->restore_particles(in);
    backend_.restore(in, format);
    world_->restore_boundaries(in, format != kStateFormatWithoutAxes);
    backend_.resume();
  }

  // Elastic energy stored in the normal springs of all overlapping pairs and wall contacts.
  double elastic_energy() const { return backend_.elastic_energy(); }
  std::size_t touching_pairs() const { return backend_.touching_pairs(); }
  // Per particle: how many other particles and boundaries it touches (saturating at 65,535).
  std::vector<std::uint16_t> contact_counts() const { return backend_.contact_counts(); }
  // How many particles a boundary (plane walls first, then bodies) checks at present (all of
  // them without candidate lists).
  std::size_t candidate_count(std::size_t boundary) const {
    return backend_.candidate_count(boundary);
  }
  // How many listed pairs the force loop reads at present, and how often that set was made.
  std::size_t close_pair_count() const { return backend_.close_pair_count(); }
  const ClosePairs& close_pairs() const { return backend_.close_pairs(); }
  // From every listed pair (after each rebuild or restore) and near the particles that moved.
  std::int64_t close_pair_refreshes() const { return backend_.close_pair_refreshes(); }
  std::int64_t close_pair_refreshes_near_moved() const {
    return backend_.close_pair_refreshes_near_moved();
  }
  // Wall time the neighbour-list rebuilds took (not saved with the state).
  double rebuild_seconds() const { return backend_.rebuild_seconds(); }

 private:
  // On the heap, so that the backend's reference to it stays valid when the Simulation moves.
  std::unique_ptr<World> world_;
  Backend backend_;
};

extern template class BasicSimulation<CpuForceLoop>;
using Simulation = BasicSimulation<CpuForceLoop>;

}  // namespace spreadsim::dem
