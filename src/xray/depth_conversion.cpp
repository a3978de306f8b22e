#include "xray/depth_conversion.hpp"

#include <algorithm>
#include <cmath>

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
