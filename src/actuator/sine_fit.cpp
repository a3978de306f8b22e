#include "actuator/sine_fit.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <numeric>

#include "analysis/real_fft.hpp"
#include "core/error.hpp"

namespace spreadsim::actuator {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * kPi;
constexpr std::size_t kMinimumSamples = 8;
// Trial frequencies per spectral bin in the coarse scan before the golden-section refinement;
// the scan keeps the refinement inside the main lobe of the residual.
constexpr int kScanPointsPerBin = 8;

// Solves the n x n row-major system a x = b by Gaussian elimination with partial pivoting.
std::vector<double> solve(std::vector<double> a, std::vector<double> b) {
  const std::size_t n = b.size();
  for (std::size_t col = 0; col < n; ++col) {
    std::size_t pivot = col;
    for (std::size_t r = col + 1; r < n; ++r)
      if (std::abs(a[r * n + col]) > std::abs(a[pivot * n + col])) pivot = r;
    if (a[pivot * n + col] == 0.0)
      throw Error("sine fit: singular least-squares problem (a constant trace?)");
    for (std::size_t c = 0; c < n; ++c) std::swap(a[col * n + c], a[pivot * n + c]);
    std::swap(b[col], b[pivot]);
    for (std::size_t r = col + 1; r < n; ++r) {
      const double factor = a[r * n + col] / a[col * n + col];
      for (std::size_t c = col; c < n; ++c) a[r * n + c] -= factor * a[col * n + c];
      b[r] -= factor * b[col];
    }
  }
  std::vector<double> x(n);
  for (std::size_t r = n; r-- > 0;) {
    double sum = b[r];
    for (std::size_t c = r + 1; c < n; ++c) sum -= a[r * n + c] * x[c];
    x[r] = sum / a[r * n + r];
  }
  return x;
}

// Least squares for the columns `basis(t)` (n functions): the normal equations J^T J p = J^T x.
template <std::size_t N, typename Basis>
std::vector<double> normal_matrix(const std::vector<double>& t, Basis basis) {
  std::vector<double> m(N * N, 0.0);
  for (double ti : t) {
    const auto g = basis(ti);
    for (std::size_t r = 0; r < N; ++r)
      for (std::size_t c = 0; c < N; ++c) m[r * N + c] += g[r] * g[c];
  }
  return m;
}

// Time measured from the middle of the trace: it decorrelates phase and frequency, which keeps
// the least-squares problems well conditioned.
struct CentredTrace {
  std::vector<double> t, x;
  double origin_s = 0.0;
};

CentredTrace centre(const Trace& trace) {
  CentredTrace s;
  s.origin_s = 0.5 * (trace.time_s.front() + trace.time_s.back());
  for (double t : trace.time_s) s.t.push_back(t - s.origin_s);
  s.x = trace.position_m;
  return s;
}

// x = a cos(w t) + b sin(w t) + c at a fixed angular frequency w.
struct LinearSine {
  double cos_m = 0.0, sin_m = 0.0, offset_m = 0.0, residual_m2 = 0.0;
};

// IEEE 1057 three-parameter fit at angular frequency w.
LinearSine fit_at(const CentredTrace& s, double w) {
  auto basis = [w](double t) {
    return std::array<double, 3>{std::cos(w * t), std::sin(w * t), 1.0};
  };
  std::vector<double> rhs(3, 0.0);
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    const auto g = basis(s.t[i]);
    for (std::size_t r = 0; r < 3; ++r) rhs[r] += g[r] * s.x[i];
  }
  const auto p = solve(normal_matrix<3>(s.t, basis), rhs);
  LinearSine fit{p[0], p[1], p[2], 0.0};
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    const auto g = basis(s.t[i]);
    const double r = s.x[i] - (fit.cos_m * g[0] + fit.sin_m * g[1] + fit.offset_m);
    fit.residual_m2 += r * r;
  }
  return fit;
}

std::vector<double> hann_spectrum_magnitude(std::vector<double> x) {
  const std::size_t n = x.size();
  const double mean = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i)
    x[i] = (x[i] - mean) *
           (0.5 - 0.5 * std::cos(kTwoPi * static_cast<double>(i) / static_cast<double>(n)));
  const auto out = analysis::real_fft(std::move(x));
  std::vector<double> magnitude(out.size());
  for (std::size_t k = 0; k < out.size(); ++k) magnitude[k] = std::abs(out[k]);
  return magnitude;
}

// The peak of the Hann-windowed spectrum in bins, refined by Gaussian interpolation of the
// three bins around it (Gasior & Gonzalez, CERN AB-Note-2004-021).
double spectral_peak_bin(const std::vector<double>& x) {
  const auto magnitude = hann_spectrum_magnitude(x);
  const auto peak = static_cast<std::size_t>(
      std::max_element(magnitude.begin() + 1, magnitude.end()) - magnitude.begin());
  if (peak < 2) throw Error("sine fit: the trace holds fewer than two periods of its oscillation");
  if (peak + 1 >= magnitude.size() || magnitude[peak - 1] <= 0.0 || magnitude[peak + 1] <= 0.0)
    return static_cast<double>(peak);
  const double lm = std::log(magnitude[peak - 1]), l0 = std::log(magnitude[peak]),
               lp = std::log(magnitude[peak + 1]);
  const double curvature = lm - 2.0 * l0 + lp;
  if (!(curvature < 0.0)) return static_cast<double>(peak);  // a flat top: no refinement
  return static_cast<double>(peak) + 0.5 * (lm - lp) / curvature;
}

// Least residual over [low, high] (angular frequencies): a scan, then golden sections around
// its best point.
double search_frequency(const CentredTrace& s, double low, double high) {
  const auto residual = [&s](double w) { return fit_at(s, w).residual_m2; };
  const int points = 2 * kScanPointsPerBin;
  const double step = (high - low) / points;
  double best = low, best_residual = residual(low);
  for (int i = 1; i <= points; ++i)
    if (const double r = residual(low + i * step); r < best_residual)
      best = low + i * step, best_residual = r;
  double a = std::max(best - step, low), b = std::min(best + step, high);
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - ratio * (b - a), d = a + ratio * (b - a);
  double rc = residual(c), rd = residual(d);
  while (b - a > 1e-12 * b) {
    if (rc < rd) {
      b = d, d = c, rd = rc;
      c = b - ratio * (b - a), rc = residual(c);
    } else {
      a = c, c = d, rc = rd;
      d = a + ratio * (b - a), rd = residual(d);
    }
  }
  return 0.5 * (a + b);
}

double wrap_phase(double phase_rad) {
  const double wrapped = std::remainder(phase_rad, kTwoPi);
  return wrapped <= -kPi ? wrapped + kTwoPi : wrapped;
}

// Standard deviations from s^2 (J^T J)^-1 with J the Jacobian of the four-parameter model
// a cos(w t) + b sin(w t) + c in (a, b, c, w); propagated to amplitude and phase by their
// gradients.
void add_uncertainties(const CentredTrace& s, double w, const LinearSine& p, SineFit& fit) {
  auto jacobian = [&](double t) {
    return std::array<double, 4>{std::cos(w * t), std::sin(w * t), 1.0,
                                 t * (p.sin_m * std::cos(w * t) - p.cos_m * std::sin(w * t))};
  };
  const auto jtj = normal_matrix<4>(s.t, jacobian);
  const double variance_m2 = p.residual_m2 / static_cast<double>(s.t.size() - 4);
  std::array<std::vector<double>, 4> inverse;  // columns of (J^T J)^-1
  for (std::size_t k = 0; k < 4; ++k) {
    std::vector<double> unit(4, 0.0);
    unit[k] = 1.0;
    inverse[k] = solve(jtj, unit);
  }
  auto std_of = [&](const std::array<double, 4>& gradient) {
    double v = 0.0;
    for (std::size_t r = 0; r < 4; ++r)
      for (std::size_t c = 0; c < 4; ++c) v += gradient[r] * inverse[c][r] * gradient[c];
    return std::sqrt(std::max(v, 0.0) * variance_m2);
  };
  const double r2 = fit.amplitude_m * fit.amplitude_m;
  fit.frequency_std_hz = std_of({0, 0, 0, 1}) / kTwoPi;
  fit.offset_std_m = std_of({0, 0, 1, 0});
  fit.amplitude_std_m = std_of({p.cos_m / fit.amplitude_m, p.sin_m / fit.amplitude_m, 0, 0});
  // phi(t = 0) = atan2(a, b) - w t_origin.
  fit.phase_std_rad = std_of({p.sin_m / r2, -p.cos_m / r2, 0, -s.origin_s});
}

}  // namespace

SineFit fit_sine_at(const Trace& trace, double frequency_hz) {
  const std::size_t n = trace.time_s.size();
  if (n < kMinimumSamples || trace.position_m.size() != n)
    throw Error("sine fit: needs at least " + std::to_string(kMinimumSamples) + " samples");
  const CentredTrace s = centre(trace);
  const double w = kTwoPi * frequency_hz;
  const LinearSine p = fit_at(s, w);
  SineFit fit;
  fit.samples = n;
  fit.frequency_hz = fit.start_frequency_hz = frequency_hz;
  fit.amplitude_m = std::hypot(p.cos_m, p.sin_m);
  fit.phase_rad = wrap_phase(std::atan2(p.cos_m, p.sin_m) - w * s.origin_s);
  fit.offset_m = p.offset_m;
  fit.residual_rms_m = std::sqrt(p.residual_m2 / static_cast<double>(n));
  return fit;
}

double SineFit::position_m(double time_s) const {
  return offset_m + amplitude_m * std::sin(kTwoPi * frequency_hz * time_s + phase_rad);
}

SineFit fit_sine(const Trace& trace) {
  const std::size_t n = trace.time_s.size();
  if (n < kMinimumSamples || trace.position_m.size() != n)
    throw Error("sine fit: needs at least " + std::to_string(kMinimumSamples) + " samples");
  const double interval_s =
      (trace.time_s.back() - trace.time_s.front()) / static_cast<double>(n - 1);
  if (!(interval_s > 0.0)) throw Error("sine fit: time must increase");
  const double bin_hz = 1.0 / (interval_s * static_cast<double>(n));
  const CentredTrace s = centre(trace);
  SineFit fit;
  fit.samples = n;
  fit.start_frequency_hz = spectral_peak_bin(s.x) * bin_hz;
  const double w =
      search_frequency(s, kTwoPi * std::max(fit.start_frequency_hz - bin_hz, 0.5 * bin_hz),
                       kTwoPi * (fit.start_frequency_hz + bin_hz));
  const LinearSine p = fit_at(s, w);
  // a cos + b sin = A sin(w t + phi') with A sin(phi') = a, A cos(phi') = b.
  fit.frequency_hz = w / kTwoPi;
  fit.amplitude_m = std::hypot(p.cos_m, p.sin_m);
  fit.phase_rad = wrap_phase(std::atan2(p.cos_m, p.sin_m) - w * s.origin_s);
  fit.offset_m = p.offset_m;
  fit.residual_rms_m = std::sqrt(p.residual_m2 / static_cast<double>(n));
  add_uncertainties(s, w, p, fit);
  return fit;
}

}  // namespace spreadsim::actuator
