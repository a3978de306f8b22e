#pragma once
// The simulation the checkpoint fuzz target restores into and its seeds are written from: three
// particles on a floor, small enough that each input is read in microseconds.
#include <memory>
#include <vector>

#include "dem/simulation.hpp"

namespace spreadsim::fuzz {

inline std::unique_ptr<dem::Simulation> checkpoint_simulation() {
  dem::SimulationSettings settings;
  settings.domain = {{0.0, 0.0, 0.0}, {1e-3, 1e-3, 1e-3}, {true, true, false}};
  settings.gravity = {0.0, 0.0, -9.81};
  dem::ParticleStore particles;
  particles.add(1, {0.3e-3, 0.5e-3, 0.02e-3}, 15e-6, settings.material.density_kg_m3);
  particles.add(2, {0.33e-3, 0.5e-3, 0.02e-3}, 15e-6, settings.material.density_kg_m3);
  particles.add(3, {0.6e-3, 0.5e-3, 0.1e-3}, 12e-6, settings.material.density_kg_m3);
  std::vector<dem::PlaneWall> floor{dem::PlaneWall{{0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, {}}};
  return std::make_unique<dem::Simulation>(settings, std::move(particles), std::move(floor));
}

}  // namespace spreadsim::fuzz
