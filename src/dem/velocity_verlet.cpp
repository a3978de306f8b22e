#include "dem/velocity_verlet.hpp"

namespace spreadsim::dem {

void move_driven_axes(World& world, double time_s, AxisHalfStep half_step) {
  for (std::size_t m = 0; m < world.meshes.size(); ++m) {
    MeshWall& body = world.meshes[m];
    if (!body.driven) continue;
    const DrivenAxis& axis = *body.driven;
    DrivenAxisState& state = world.driven_states[m];
    half_step(axis, state, time_s, world.time_step, dot(world.mesh_loads[m].force, axis.direction));
    place_on_axis(body.motion, axis, state);
  }
}

}  // namespace spreadsim::dem
