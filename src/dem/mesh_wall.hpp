#pragma once
// A rigid tool or boundary made of triangles (a roller, a blade, a piston, an STL part) moving
// by a motion law. Contact with a particle is at the closest point of the whole mesh, so there is
// one contact per particle and body; the body's surface velocity there enters the contact law.
#include <memory>
#include <string>

#include "geometry/mesh_index.hpp"
#include "motion/motion_law.hpp"

namespace spreadsim::dem {

struct MeshWall {
  std::string name;
  std::shared_ptr<const geometry::MeshIndex> surface;  // in the body frame
  motion::BodyMotion motion;                           // places the body frame in the world
  double friction = 0.8;
  double surface_energy_factor = 1.0;
};

// Total load the particles put on a body at the last force evaluation.
struct BodyLoad {
  Vec3 force;
  Vec3 torque;  // about the body's reference point
};

}  // namespace spreadsim::dem
