#pragma once
// When a particle loop is worth spreading over threads.
#include <omp.h>

#include <cstddef>

namespace spreadsim::dem {

// Below this many particles per thread, forking and joining threads (and, on a busy machine,
// waiting for a descheduled one) costs more than the work they would share.
inline constexpr long kMinParticlesPerThread = 128;

inline bool worth_threading(std::size_t particles) {
  return static_cast<long>(particles) >= kMinParticlesPerThread * omp_get_max_threads();
}

}  // namespace spreadsim::dem
