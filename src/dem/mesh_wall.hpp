#pragma once
// A rigid tool or boundary (a roller, a blade, a piston, an STL part, an analytic cylinder) moving
// by a motion law. Contact with a particle is at the closest point of the whole surface, so there
// is one contact per particle and body; the body's surface velocity there enters the contact law.
#include <optional>
#include <string>

#include "dem/body_surface.hpp"
#include "dem/driven_axis.hpp"
#include "dem/kernels/contact_parameters.hpp"
#include "motion/motion_law.hpp"

namespace spreadsim::dem {

struct MeshWall {
  std::string name;
  BodySurface surface;        // in the body frame
  motion::BodyMotion motion;  // places the body frame in the world
  double friction = 0.8;
  double surface_energy_factor = 1.0;
  // A body of its own material: the contact's constants (derive_pair_parameters), in place of
  // the powder's with the friction and surface energy factor above.
  std::optional<ContactParameters> contact = std::nullopt;
  // Along this axis the body follows its drive, springs and the particles' load
  // (dem/driven_axis.hpp) besides its laws.
  std::optional<DrivenAxis> driven = std::nullopt;
};

// Total load the particles put on a body at the last force evaluation.
struct BodyLoad {
  Vec3 force;
  Vec3 torque;  // about the body's reference point
};

}  // namespace spreadsim::dem
