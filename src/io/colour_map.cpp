#include "io/colour_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace spreadsim::io {
namespace {

// Matt Zucker's 6th-order least-squares polynomial fit to matplotlib's viridis (CC0, public
// domain): one polynomial per channel, coefficients c0..c6 of t^0..t^6 for R, G and B. It avoids
// shipping the 256-entry table and is visually indistinguishable from it.
constexpr std::array<std::array<double, 3>, 7> kViridisCoefficients{{
    {0.2777273272234177, 0.005407344544966578, 0.3340998053353061},
    {0.1050930431085774, 1.404613529898575, 1.384590162594685},
    {-0.3308618287255563, 0.214847559468213, 0.09509516302823659},
    {-4.634230498983486, -5.799100973351585, -19.33244095627987},
    {6.228269936347081, 14.17993336680509, 56.69055260068105},
    {4.776384997670288, -13.74514537774601, -65.35303263337234},
    {-5.435455855934631, 4.645852612178535, 26.3124352495832},
}};

}  // namespace

std::array<std::uint8_t, 3> viridis(double t) {
  t = std::isnan(t) ? 0.0 : std::clamp(t, 0.0, 1.0);
  std::array<std::uint8_t, 3> colour{};
  for (std::size_t channel = 0; channel < 3; ++channel) {
    double value = 0.0;  // Horner's scheme, highest power first
    for (std::size_t k = kViridisCoefficients.size(); k-- > 0;)
      value = value * t + kViridisCoefficients[k][channel];
    colour[channel] = static_cast<std::uint8_t>(std::lround(std::clamp(value, 0.0, 1.0) * 255.0));
  }
  return colour;
}

}  // namespace spreadsim::io
