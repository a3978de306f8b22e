#pragma once
// The state a run advances, whichever backend computes its forces: the particles, the plane walls
// and bodies, each particle's contact history with each of them, the bodies' loads and driven
// axes, and the clock. The pairs' contact history lies with the pairs (dem/neighbour_list.hpp),
// which the backend finds and keeps; a checkpoint holds the world and the backend's list.
#include <cstdint>
#include <optional>
#include <vector>

#include "core/binary_archive.hpp"
#include "dem/contact_law.hpp"
#include "dem/driven_axis.hpp"
#include "dem/mesh_wall.hpp"
#include "dem/particles.hpp"
#include "dem/plane_wall.hpp"
#include "dem/simulation_settings.hpp"

namespace spreadsim::dem {

// A particle whose state is not finite or whose speed passed a limit: the run has gone unstable.
struct Instability {
  std::int64_t particle_id = 0;
  Vec3 position;
  double speed_m_s = 0.0;
};

struct alignas(64) World {
  // Checks the particles, bodies and time step (an error names the user's step and the stable
  // one) and fills in what follows from them: the neighbour reach of the material's law, the
  // particles' surface energies, each boundary's contact constants and an empty history.
  World(SimulationSettings settings, ParticleStore particles, std::vector<PlaneWall> walls,
        std::vector<MeshWall> meshes);

  SimulationSettings settings;
  ParticleStore particles;
  std::vector<PlaneWall> walls;
  std::vector<MeshWall> meshes;
  ContactParameters pair_parameters;               // of two particles, from the material
  std::vector<ContactParameters> wall_parameters;  // per boundary (plane walls, then bodies)
  // Per boundary (plane walls, then bodies) and particle: the contact history, and whether live.
  std::vector<std::vector<ContactHistory>> wall_history;
  std::vector<std::vector<std::uint8_t>> wall_touching;
  std::vector<BodyLoad> mesh_loads;            // per body, at the last forces
  std::vector<DrivenAxisState> driven_states;  // per body (at rest for a body without an axis)
  double time = 0.0;
  double time_step = 0.0;
  std::int64_t steps = 0;
  std::int64_t removed = 0;

  double stable_time_step() const;
  // How many particles touch boundary `boundary` (plane walls, then bodies) at present.
  std::size_t touching(std::size_t boundary) const;
  // Indices of the particles inside the keep regions (empty when there are none: keep all).
  std::vector<std::uint32_t> particles_to_keep() const;
  // Each particle's surface-energy factor from its id, when the material scatters them: the same
  // factors whatever order the particles are in, and after a restore.
  void assign_surface_energies();
  // The first particle (by index) with a non-finite position or velocity or a speed above
  // `speed_limit_m_s`, if any.
  std::optional<Instability> find_instability(double speed_limit_m_s) const;

  // The world's part of a checkpoint, in two pieces around the backend's: the clock and the
  // particles, then the boundaries' contact history, loads and driven axes. A restore checks
  // what it reads against the scenario this world was built from (`with_axes`: a checkpoint of
  // format 2 has no axes' states; the bodies are then at rest on them).
  void save_particles(BinaryWriter& out) const;
  void save_boundaries(BinaryWriter& out) const;
  void restore_particles(BinaryReader& in);
  void restore_boundaries(BinaryReader& in, bool with_axes);
};

}  // namespace spreadsim::dem
