#pragma once
// Statistics of any 2D map with a pixel size, shared by simulated and measured layers (DESIGN.md
// sections 5 and 6): coverage, histogram and CDF, the 2D power spectral density normalised so that
// its sum equals the variance (Parseval), its radial integral and directional sectors, and the
// wavelength of peak variance. Frequencies are in cycles per metre.
#include <cstddef>
#include <vector>

#include "analysis/map2d.hpp"

namespace spreadsim::analysis {

struct CoverageStatistics {
  double coverage = 0.0;      // share of pixels with value > threshold
  double mean = 0.0;          // over all pixels
  double mean_covered = 0.0;  // over pixels above the threshold (0 if none)
  double variance = 0.0;      // over all pixels (population)
};
CoverageStatistics coverage_statistics(const Map2D& map, double threshold);

// Histogram over [min, max] of the map in `bins` equal bins, and the CDF at each bin's upper edge.
struct Distribution {
  std::vector<double> upper_edge;
  std::vector<std::size_t> count;
  std::vector<double> cumulative;  // share of pixels <= upper_edge; last value 1
};
Distribution value_distribution(const Map2D& map, std::size_t bins = 100);

// |FFT|^2 of the mean-subtracted map, divided by N^2 so that the sum over all bins is the
// variance. Bins in FFT order: kx in [0, nx), ky in [0, ny); frequency_x(kx) is signed.
struct PowerSpectrum2D {
  std::size_t nx = 0, ny = 0;
  double df_x = 0.0, df_y = 0.0;  // 1 / (n pixel)
  std::vector<double> power;      // power[ky * nx + kx]
  double frequency_x(std::size_t kx) const;
  double frequency_y(std::size_t ky) const;
  double total() const;
};
// With `hann`, a 2D Hann window scaled to preserve power (divided by the RMS of the window).
PowerSpectrum2D power_spectrum(const Map2D& map, bool hann = false);

// Radial power spectral density on rings of width df = max(df_x, df_y): the sum of the bins in a
// ring divided by df, so that the integral over f equals the variance of the map. `spreading` and
// `transverse` keep only bins whose wave vector lies within the sector half-angle of the x (resp.
// y) axis, both lobes.
struct RadialSpectrum {
  double df = 0.0;
  std::vector<double> frequency;                     // ring centres [1/m]
  std::vector<double> total, spreading, transverse;  // [value^2 m]
};
RadialSpectrum radial_spectrum(const PowerSpectrum2D& spectrum,
                               double sector_half_angle_deg = 15.0);

// Wavelength 1/f [m] of the largest density in [f_min, f_max]; NaN when the band has no ring or
// no power.
double peak_wavelength(const RadialSpectrum& spectrum, const std::vector<double>& density,
                       double f_min, double f_max);

// How a depth map is judged; the study's values by default (coverage above 10 um, sectors of
// +-15 deg, peak wavelength searched in 1-10 per mm).
struct MapStatisticsSettings {
  double coverage_threshold_m = 10e-6;
  double sector_half_angle_deg = 15.0;
  double band_min_per_m = 1e3, band_max_per_m = 1e4;
  bool hann_window = false;
};

// The settings as the commands and the Python module take them: micrometres, degrees and a band
// min,max in 1/mm. Throws spreadsim::Error for a band of other than two values or max <= min.
MapStatisticsSettings statistics_settings(double coverage_threshold_um, double sector_deg,
                                          const std::vector<double>& band_per_mm, bool hann);

// Everything the study reports about one depth map, simulated or measured.
struct MapSummary {
  CoverageStatistics statistics;
  Distribution distribution;
  RadialSpectrum spectrum;
  double peak_wavelength_total_m = 0.0, peak_wavelength_spreading_m = 0.0,
         peak_wavelength_transverse_m = 0.0;  // NaN when the band holds no power
};
MapSummary summarise_map(const Map2D& map, const MapStatisticsSettings& settings);
// The summary's peak wavelengths, from its spectrum as it stands (e.g. a mean over repeats).
void find_peak_wavelengths(MapSummary& summary, const MapStatisticsSettings& settings);

}  // namespace spreadsim::analysis
