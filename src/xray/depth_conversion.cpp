#include "xray/depth_conversion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/csv_table.hpp"
#include "core/error.hpp"
#include "core/format.hpp"
#include "xray/interpolation.hpp"

namespace spreadsim::xray {

std::vector<CalibrationPoint> read_calibration(const std::filesystem::path& file) {
  const CsvTable csv(file);
  const std::size_t t = csv.column("transmission"), h = csv.column("effective_depth_um");
  std::vector<CalibrationPoint> points;
  for (const auto& row : csv.rows()) {
    points.push_back({csv.number(row, t), csv.number(row, h) * 1e-6});
    if (!(points.back().transmission > 0.0 && points.back().transmission <= 1.0))
      throw Error(csv.where(row) + ": transmission must lie in (0, 1]");
  }
  if (points.empty()) throw Error(file.string() + ": no calibration points");
  return points;
}

DepthConversion DepthConversion::beer_lambert(double attenuation_per_m) {
  if (!(attenuation_per_m > 0.0 && std::isfinite(attenuation_per_m)))
    throw Error("attenuation coefficient must be positive, not " +
                format_number(attenuation_per_m, "1/m"));
  return DepthConversion({0.0, 1.0}, {0.0, 1.0 / attenuation_per_m}, false);
}

DepthConversion DepthConversion::polychromatic(const std::vector<SpectralShare>& shares) {
  double least = std::numeric_limits<double>::infinity(), total = 0.0;
  for (const auto& s : shares) {
    if (!(s.attenuation_per_m > 0.0 && std::isfinite(s.attenuation_per_m)))
      throw Error("attenuation coefficient must be positive, not " +
                  format_number(s.attenuation_per_m, "1/m"));
    if (!(s.weight >= 0.0 && std::isfinite(s.weight)))
      throw Error("a spectrum's weights must be finite and >= 0");
    if (s.weight > 0.0) least = std::min(least, s.attenuation_per_m);
    total += s.weight;
  }
  if (!(total > 0.0)) throw Error("the spectrum has no photons");
  // -ln(sum w e^(-mu h) / sum w) as a log-sum-exp: deep nodes would underflow the plain sum.
  struct Term {
    double mu, log_weight;
  };
  std::vector<Term> terms;  // the shares with photons
  for (const auto& s : shares)
    if (s.weight > 0.0) terms.push_back({s.attenuation_per_m, std::log(s.weight)});
  const auto optical_depth_at = [&](double h) {
    double top = -std::numeric_limits<double>::infinity();
    for (const Term& t : terms) top = std::max(top, t.log_weight - t.mu * h);
    double sum = 0.0;
    for (const Term& t : terms) sum += std::exp(t.log_weight - t.mu * h - top);
    return std::log(total) - top - std::log(sum);
  };
  // Quadratic spacing: fine where the curve bends most (shallow depths, where layers lie).
  constexpr int intervals = 4096;
  const double deepest = 50.0 / least;
  std::vector<double> optical_depth{0.0}, depth{0.0};
  for (int k = 1; k <= intervals; ++k) {
    const double f = static_cast<double>(k) / intervals;
    depth.push_back(deepest * f * f);
    optical_depth.push_back(optical_depth_at(depth.back()));
  }
  return DepthConversion(std::move(optical_depth), std::move(depth), false);
}

DepthConversion DepthConversion::calibration(std::vector<CalibrationPoint> points,
                                             const std::string& source) {
  std::sort(points.begin(), points.end(),
            [](const auto& a, const auto& b) { return a.transmission > b.transmission; });
  std::vector<double> optical_depth, depth;
  if (points.empty() || points.front().transmission < 1.0) {
    optical_depth.push_back(0.0);
    depth.push_back(0.0);
  }
  for (const auto& p : points) {
    if (!(p.transmission > 0.0 && p.transmission <= 1.0))
      throw Error(source + ": transmission " + format_number(p.transmission) + " outside (0, 1]");
    if (!(p.depth_m >= 0.0)) throw Error(source + ": negative effective depth");
    optical_depth.push_back(-std::log(p.transmission));
    depth.push_back(p.depth_m);
  }
  for (std::size_t k = 1; k < depth.size(); ++k)
    if (!(optical_depth[k] > optical_depth[k - 1] && depth[k] > depth[k - 1]))
      throw Error(source + ": effective depth must grow strictly as transmission falls (at T = " +
                  format_number(std::exp(-optical_depth[k])) + ")");
  if (depth.front() != 0.0) throw Error(source + ": transmission 1 must mean depth 0");
  if (depth.size() < 2) throw Error(source + ": needs a point with transmission below 1");
  return DepthConversion(std::move(optical_depth), std::move(depth), true);
}

double DepthConversion::depth_m(double transmission) const {
  return piecewise_linear(optical_depth_, depth_m_, -std::log(transmission));
}

double DepthConversion::transmission(double depth_m) const {
  return std::exp(-piecewise_linear(depth_m_, optical_depth_, depth_m));
}

bool DepthConversion::extrapolated(double transmission) const {
  return calibrated_ && -std::log(transmission) > optical_depth_.back();
}

}  // namespace spreadsim::xray
