#pragma once
// The formats of a checkpoint's state: 5 holds the drift frame (dem/drift_frame.hpp) beside the
// rows' estimated work of 4, which replaced the thread ranges of 3, which added the driven axes'
// states to 2.
#include <cstdint>

#include "core/binary_archive.hpp"

namespace spreadsim::dem {

inline constexpr std::uint64_t kStateFormat = 5;
inline constexpr std::uint64_t kStateFormatWithoutFrame = 4;
inline constexpr std::uint64_t kStateFormatWithRanges = 3;
inline constexpr std::uint64_t kStateFormatWithoutAxes = 2;
// Throws unless a checkpoint's `format` is one this spreadsim reads.
void check_state_format(const BinaryReader& in, std::uint64_t format);

}  // namespace spreadsim::dem
