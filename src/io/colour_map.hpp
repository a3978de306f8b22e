#pragma once
// Perceptually uniform colour map for heatmaps: lightness rises monotonically with the value, so
// a map reads correctly in greyscale and for colour-blind readers.
#include <array>
#include <cstdint>

namespace spreadsim::io {

// Viridis at t in [0, 1] (clamped; NaN gives t = 0) as 8-bit sRGB.
std::array<std::uint8_t, 3> viridis(double t);

}  // namespace spreadsim::io
