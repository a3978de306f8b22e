#pragma once
// What a run is made of besides its particles and boundaries: the box, gravity, the material, the
// time step, the neighbour search and which particles it keeps.
#include <vector>

#include "core/vec3.hpp"
#include "dem/domain.hpp"
#include "dem/material.hpp"
#include "dem/neighbour_list.hpp"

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
  // The drift since the neighbour build is measured in a frame moving with most of the powder
  // (dem/drift_frame.hpp). Off, at rest: more rebuilds, the same contacts (not the same bits:
  // lists built at other steps sum the forces in another order).
  bool drift_frame = true;
};

// The neighbour settings with the pair reach of the material's contact law filled in.
NeighbourSettings with_reach_of(const Material& material, NeighbourSettings settings);
// The shortest periodic length a run allows: three cells of the grid of particles up to
// `largest_radius` (a pair's partners must lie in the neighbouring cells, once each).
double shortest_periodic_length(const Material& material, const NeighbourSettings& settings,
                                double largest_radius);

}  // namespace spreadsim::dem
