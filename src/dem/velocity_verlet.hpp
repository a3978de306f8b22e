#pragma once
// The integrator: velocity Verlet, advancing a World with the forces a backend computes. The
// backend owns how (threads, lists, a device); the integrator owns the order of a step and the
// bodies' driven axes.
#include <concepts>
#include <cstdint>

#include "dem/world.hpp"

namespace spreadsim::dem {

// What a drift found: whether some particle has moved far enough that the backend must find its
// pairs again, since the last rebuild (beyond the skin) or since its close pairs (the margin).
struct Moved {
  bool beyond_skin, beyond_margin;
};

// What the integrator asks of a backend (the CPU's: dem/cpu_force_loop.hpp). kick_and_drift(k)
// gives every particle k half kicks (kernels/verlet.hpp) and the drift; compute_forces(close)
// gives the forces on every particle and body at the world's time and, with close, each particle
// the step's closing half kick as well.
template <typename Backend>
concept ForceBackend = requires(Backend backend, int kicks, bool close_step) {
  { backend.kick_and_drift(kicks) } -> std::same_as<Moved>;
  backend.rebuild();
  backend.note_moved_beyond_margin();
  backend.compute_forces(close_step);
};

// One half of a step of the bodies' driven axes (dem/driven_axis.hpp: open_axis_step or
// close_axis_step) from the step's start `time_s`, with the bodies' loads at hand.
using AxisHalfStep = void (*)(const DrivenAxis&, DrivenAxisState&, double, double, double);
void move_driven_axes(World& world, double time_s, AxisHalfStep half_step);

struct VelocityVerlet {
  // A step is a half kick and a drift, the forces, and a second half kick. Within a run, the
  // second half kick of a step waits for the first of the next, and the backend does both in the
  // pass that drifts: a pass through memory fewer per step (a large system does not fit in cache).
  // The two kicks are applied one after the other, as in separate steps, so the results are the
  // same bit for bit; the run's last step closes at once (bench/README.md, "Design choices").
  // Returns the particle-steps taken: the particles present after each step, summed.
  template <ForceBackend Backend>
  static std::int64_t advance(World& world, Backend& backend, std::int64_t steps) {
    std::int64_t particle_steps = 0;
    for (std::int64_t s = 0; s < steps; ++s) {
      const Moved moved = backend.kick_and_drift(s == 0 ? 1 : 2);
      const double step_start = world.time;
      move_driven_axes(world, step_start, open_axis_step);
      world.time += world.time_step;
      if (moved.beyond_skin) backend.rebuild();
      if (moved.beyond_margin) backend.note_moved_beyond_margin();
      backend.compute_forces(s + 1 == steps);
      move_driven_axes(world, step_start, close_axis_step);
      ++world.steps;
      particle_steps += static_cast<std::int64_t>(world.particles.size());
    }
    return particle_steps;
  }
};

}  // namespace spreadsim::dem
