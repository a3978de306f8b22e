#pragma once
// The cohesive-pile workload (shared/bench/cohesive-pile) after a few steps, as the input of the
// micro-benchmarks: a dense cohesive packing with the study's material, history live.
#include "process/benchmark_workload.hpp"

namespace spreadsim::bench {

inline dem::Simulation settled_pile(int steps = 20) {
  auto w = process::load_benchmark_workload("cohesive-pile",
                                            process::default_workload_particles("cohesive-pile"));
  dem::Simulation sim(w.settings, std::move(w.particles), w.walls);
  sim.run(steps);
  return sim;
}

}  // namespace spreadsim::bench
