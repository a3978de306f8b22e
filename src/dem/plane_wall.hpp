#pragma once
// An infinite plane wall, optionally moving with a constant velocity. Particles live on the side
// its normal points to; a wall uses the particle law with R* = R_i and m* = m_i.
#include <optional>

#include "core/vec3.hpp"
#include "dem/kernels/contact_parameters.hpp"

namespace spreadsim::dem {

struct PlaneWall {
  Vec3 point;     // a point on the plane at t = 0
  Vec3 normal;    // unit normal towards the particles
  Vec3 velocity;  // constant velocity of the plane (its motion along the plane slides its surface)
  double friction = 0.8;
  double surface_energy_factor = 1.0;
  std::optional<ContactParameters> contact = std::nullopt;  // of its own material (see MeshWall)

  Vec3 point_at(double time) const { return point + time * velocity; }
  // Distance of `position` from the plane at `time` along the normal (negative behind it).
  double height_of(const Vec3& position, double time) const {
    return dot(position - point_at(time), normal);
  }
};

}  // namespace spreadsim::dem
