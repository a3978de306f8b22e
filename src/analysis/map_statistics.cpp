#include "analysis/map_statistics.hpp"

#include "analysis/real_fft.hpp"
#include "core/error.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

namespace spreadsim::analysis {

namespace {

double mean_of(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  return v.empty() ? 0.0 : sum / static_cast<double>(v.size());
}

// Two-pass population variance: avoids the cancellation of E[x^2] - E[x]^2 on offset maps.
double variance_of(const std::vector<double>& v, double mean) {
  double sum = 0.0;
  for (double x : v) sum += (x - mean) * (x - mean);
  return v.empty() ? 0.0 : sum / static_cast<double>(v.size());
}

// Symmetric (half-sample shifted) Hann window of length n.
std::vector<double> hann_window(std::size_t n) {
  std::vector<double> w(n);
  for (std::size_t i = 0; i < n; ++i)
    w[i] = 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * (static_cast<double>(i) + 0.5) /
                                 static_cast<double>(n)));
  return w;
}

// Multiplies by wx(ix) wy(iy) / sqrt(mean(w^2)). mean(w^2) of a separable window factorises, and
// dividing by its root keeps the expected power of a stationary field unchanged.
void apply_hann(std::vector<double>& field, std::size_t nx, std::size_t ny) {
  const auto wx = hann_window(nx), wy = hann_window(ny);
  double msx = 0.0, msy = 0.0;
  for (double w : wx) msx += w * w;
  for (double w : wy) msy += w * w;
  const double scale =
      1.0 / std::sqrt(msx / static_cast<double>(nx) * msy / static_cast<double>(ny));
  for (std::size_t iy = 0; iy < ny; ++iy)
    for (std::size_t ix = 0; ix < nx; ++ix) field[iy * nx + ix] *= wx[ix] * wy[iy] * scale;
}

// Half-spectrum |F|^2 of a real ny x nx row-major field: ny rows of nx/2 + 1 bins.
std::vector<double> half_power(std::vector<double>& field, std::size_t nx, std::size_t ny) {
  const auto out = real_fft_2d(field, nx, ny);
  std::vector<double> power(out.size());
  for (std::size_t i = 0; i < out.size(); ++i) power[i] = std::norm(out[i]);
  return power;
}

double signed_frequency(std::size_t k, std::size_t n, double df) {
  const double kk =
      k <= n / 2 ? static_cast<double>(k) : static_cast<double>(k) - static_cast<double>(n);
  return kk * df;
}

}  // namespace

CoverageStatistics coverage_statistics(const Map2D& map, double threshold) {
  CoverageStatistics s;
  if (map.values.empty()) return s;
  std::size_t covered = 0;
  double covered_sum = 0.0;
  for (double v : map.values)
    if (v > threshold) {
      ++covered;
      covered_sum += v;
    }
  const double n = static_cast<double>(map.values.size());
  s.coverage = static_cast<double>(covered) / n;
  s.mean = mean_of(map.values);
  s.mean_covered = covered > 0 ? covered_sum / static_cast<double>(covered) : 0.0;
  s.variance = variance_of(map.values, s.mean);
  return s;
}

Distribution value_distribution(const Map2D& map, std::size_t bins) {
  Distribution d;
  if (map.values.empty()) return d;
  const auto [lo_it, hi_it] = std::minmax_element(map.values.begin(), map.values.end());
  const double lo = *lo_it, hi = *hi_it;
  // A constant map has no range to divide: one bin at its value holds everything.
  if (bins == 0 || hi <= lo) bins = 1;
  const double width = (hi - lo) / static_cast<double>(bins);
  d.count.assign(bins, 0);
  for (double v : map.values) {
    // ceil - 1 puts a value lying exactly on an upper edge into that bin, matching "CDF = share <=
    // edge".
    const double pos = width > 0.0 ? std::ceil((v - lo) / width) - 1.0 : 0.0;
    const auto b = static_cast<std::size_t>(std::clamp(pos, 0.0, static_cast<double>(bins - 1)));
    ++d.count[b];
  }
  d.upper_edge.resize(bins);
  d.cumulative.resize(bins);
  std::size_t running = 0;
  for (std::size_t b = 0; b < bins; ++b) {
    d.upper_edge[b] = b + 1 == bins ? hi : lo + static_cast<double>(b + 1) * width;
    running += d.count[b];
    d.cumulative[b] = static_cast<double>(running) / static_cast<double>(map.values.size());
  }
  return d;
}

double PowerSpectrum2D::frequency_x(std::size_t kx) const {
  return signed_frequency(kx, nx, df_x);
}
double PowerSpectrum2D::frequency_y(std::size_t ky) const {
  return signed_frequency(ky, ny, df_y);
}
double PowerSpectrum2D::total() const {
  double sum = 0.0;
  for (double p : power) sum += p;
  return sum;
}

PowerSpectrum2D power_spectrum(const Map2D& map, bool hann) {
  PowerSpectrum2D s;
  if (map.nx == 0 || map.ny == 0) return s;
  s.nx = map.nx;
  s.ny = map.ny;
  s.df_x = 1.0 / map.width_m();
  s.df_y = 1.0 / map.height_m();
  std::vector<double> field = map.values;
  const double mean = mean_of(field);
  for (double& v : field) v -= mean;
  if (hann) apply_hann(field, s.nx, s.ny);
  const auto half = half_power(field, s.nx, s.ny);
  // Parseval: sum |F|^2 = N sum g^2, so |F|^2 / N^2 sums to mean(g^2). The DC bin holds N^2
  // mean(g)^2 (rounding of the mean, or the windowed mean); dropping it leaves exactly var(g).
  const double n = static_cast<double>(s.nx * s.ny);
  const double norm = 1.0 / (n * n);
  const std::size_t nh = s.nx / 2 + 1;
  s.power.assign(s.nx * s.ny, 0.0);
  for (std::size_t ky = 0; ky < s.ny; ++ky)
    for (std::size_t kx = 0; kx < s.nx; ++kx) {
      // r2c stores kx <= nx/2; the rest follow from Hermitian symmetry F(-k) = conj F(k).
      const bool stored = kx < nh;
      const std::size_t hx = stored ? kx : s.nx - kx;
      const std::size_t hy = stored ? ky : (s.ny - ky) % s.ny;
      s.power[ky * s.nx + kx] = half[hy * nh + hx] * norm;
    }
  s.power[0] = 0.0;
  return s;
}

RadialSpectrum radial_spectrum(const PowerSpectrum2D& spectrum, double sector_half_angle_deg) {
  RadialSpectrum r;
  if (spectrum.power.empty()) return r;
  r.df = std::max(spectrum.df_x, spectrum.df_y);
  // Rings are centred on k df; the corner bin (nx/2, ny/2) has the largest |f|.
  const auto ring = [&](double fx, double fy) {
    return static_cast<std::size_t>(std::floor(std::hypot(fx, fy) / r.df + 0.5));
  };
  const std::size_t rings =
      ring(spectrum.frequency_x(spectrum.nx / 2), spectrum.frequency_y(spectrum.ny / 2)) + 1;
  r.frequency.resize(rings);
  for (std::size_t k = 0; k < rings; ++k) r.frequency[k] = static_cast<double>(k) * r.df;
  r.total.assign(rings, 0.0);
  r.spreading.assign(rings, 0.0);
  r.transverse.assign(rings, 0.0);
  const double half_angle = sector_half_angle_deg * std::numbers::pi / 180.0;
  for (std::size_t ky = 0; ky < spectrum.ny; ++ky)
    for (std::size_t kx = 0; kx < spectrum.nx; ++kx) {
      const double fx = spectrum.frequency_x(kx), fy = spectrum.frequency_y(ky);
      const double density = spectrum.power[ky * spectrum.nx + kx] / r.df;
      const std::size_t k = ring(fx, fy);
      r.total[k] += density;
      // Angles folded into the first quadrant count both lobes (+f and -f) of each axis.
      if (std::atan2(std::abs(fy), std::abs(fx)) <= half_angle) r.spreading[k] += density;
      if (std::atan2(std::abs(fx), std::abs(fy)) <= half_angle) r.transverse[k] += density;
    }
  return r;
}

double peak_wavelength(const RadialSpectrum& spectrum, const std::vector<double>& density,
                       double f_min, double f_max) {
  double best = 0.0, best_f = 0.0;
  const std::size_t n = std::min(spectrum.frequency.size(), density.size());
  for (std::size_t k = 0; k < n; ++k) {
    const double f = spectrum.frequency[k];
    // f = 0 has no wavelength; it only holds the (removed) mean anyway.
    if (f <= 0.0 || f < f_min || f > f_max) continue;
    if (density[k] > best) {
      best = density[k];
      best_f = f;
    }
  }
  return best > 0.0 ? 1.0 / best_f : std::numeric_limits<double>::quiet_NaN();
}

MapSummary summarise_map(const Map2D& map, const MapStatisticsSettings& s) {
  MapSummary m;
  m.statistics = coverage_statistics(map, s.coverage_threshold_m);
  m.distribution = value_distribution(map);
  m.spectrum = radial_spectrum(power_spectrum(map, s.hann_window), s.sector_half_angle_deg);
  find_peak_wavelengths(m, s);
  return m;
}

void find_peak_wavelengths(MapSummary& m, const MapStatisticsSettings& s) {
  const auto peak = [&](const std::vector<double>& density) {
    return peak_wavelength(m.spectrum, density, s.band_min_per_m, s.band_max_per_m);
  };
  m.peak_wavelength_total_m = peak(m.spectrum.total);
  m.peak_wavelength_spreading_m = peak(m.spectrum.spreading);
  m.peak_wavelength_transverse_m = peak(m.spectrum.transverse);
}

MapStatisticsSettings statistics_settings(double coverage_threshold_um, double sector_deg,
                                          const std::vector<double>& band_per_mm, bool hann) {
  if (band_per_mm.size() != 2 || !(band_per_mm[1] > band_per_mm[0]))
    throw Error("--band-per-mm: expected min,max with max > min");
  MapStatisticsSettings s;
  s.coverage_threshold_m = coverage_threshold_um * 1e-6;
  s.sector_half_angle_deg = sector_deg;
  s.band_min_per_m = band_per_mm[0] * 1e3;
  s.band_max_per_m = band_per_mm[1] * 1e3;
  s.hann_window = hann;
  return s;
}

}  // namespace spreadsim::analysis
