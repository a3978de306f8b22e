#pragma once
// Particle states as text tables: CSV with a header (id,x,y,z,diameter[,vx,vy,vz][,wx,wy,wz], SI)
// and the whitespace-separated benchmark format (`# id x y z diameter vx vy vz [wx wy wz]`).
#include <cstdint>
#include <filesystem>
#include <vector>

#include "core/vec3.hpp"
#include "dem/particles.hpp"

namespace spreadsim::io {

struct ParticleRecord {
  std::int64_t id = 0;
  Vec3 position;
  double diameter = 0.0;
  Vec3 velocity;
  Vec3 angular_velocity;
};

// Reads either format (chosen by the first line: a `#` comment means whitespace columns).
// Errors name the file, the line and the column.
std::vector<ParticleRecord> read_particle_table(const std::filesystem::path& file);
void write_particle_csv(const std::filesystem::path& file, const dem::ParticleStore& particles);

}  // namespace spreadsim::io
