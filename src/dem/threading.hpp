#pragma once
// When a particle loop is worth spreading over threads.
#include <omp.h>

#include <cstddef>
#include <utility>

namespace spreadsim::dem {

// Below this many particles per thread, forking and joining threads (and, on a busy machine,
// waiting for a descheduled one) costs more than the work they would share.
inline constexpr long kMinParticlesPerThread = 128;

inline bool worth_threading(std::size_t particles) {
  return static_cast<long>(particles) >= kMinParticlesPerThread * omp_get_max_threads();
}

// The size of a cache line on the machines spreadsim runs on (x86-64 and AArch64 servers).
inline constexpr std::size_t kCacheLine = 64;

// A per-thread value (a range's loads, pairs or candidates) on cache lines of its own: in an
// array of them, a thread that writes its value (a vector's end at each push_back) does not take
// the line from another thread working on its own beside it, nor from one reading what lies next
// to it in memory.
template <typename T>
struct alignas(kCacheLine) OwnCacheLines : T {
  OwnCacheLines() = default;
  OwnCacheLines(T value) : T(std::move(value)) {}  // NOLINT: implicit, as T is
};

}  // namespace spreadsim::dem
