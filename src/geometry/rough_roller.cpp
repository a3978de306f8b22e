#include "geometry/rough_roller.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "core/error.hpp"
#include "core/standard_normal.hpp"

namespace spreadsim::geometry {
namespace {

constexpr double pi = std::numbers::pi;

// The vertex grid: `around` columns over the circumference, `field_rows` rows over one period of
// the axis, and the rows from first_row to last_row (any integer, taken modulo field_rows).
struct Grid {
  int around = 0, field_rows = 0;
  long first_row = 0, last_row = 0;
  double row_pitch = 0.0;
};

Grid grid_for(double diameter, int segments, double y_begin, double y_end, double period,
              double correlation) {
  if (!(diameter > 0.0) || segments < 3 || !(y_end > y_begin) || !(period > 0.0) ||
      !(correlation > 0.0))
    throw Error(
        "a rough roller needs a positive diameter, period and correlation length, at "
        "least 3 segments and y_end > y_begin");
  const double pitch = 0.25 * correlation;
  Grid g;
  g.around = std::max(segments, static_cast<int>(std::ceil(pi * diameter / pitch)));
  g.field_rows = std::max(3, static_cast<int>(std::ceil(period / pitch)));
  g.row_pitch = period / g.field_rows;
  g.first_row = static_cast<long>(std::floor(y_begin / g.row_pitch));
  g.last_row = static_cast<long>(std::ceil(y_end / g.row_pitch));
  return g;
}

// Periodic Gaussian smoothing of white noise along one axis of a field stored row by row:
// a kernel exp(-2 s^2 / l^2) gives the autocorrelation exp(-s^2 / l^2).
std::vector<double> smoothed(const std::vector<double>& field, int columns, int rows,
                             bool along_columns, double pitch, double correlation) {
  const int n = along_columns ? columns : rows;
  const int reach = std::min(n / 2, static_cast<int>(std::ceil(2.0 * correlation / pitch)));
  std::vector<double> kernel(2 * reach + 1);
  for (int k = -reach; k <= reach; ++k)
    kernel[k + reach] = std::exp(-2.0 * std::pow(k * pitch / correlation, 2));
  std::vector<double> out(field.size(), 0.0);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c)
      for (int k = -reach; k <= reach; ++k) {
        const int cc = along_columns ? ((c + k) % n + n) % n : c;
        const int rr = along_columns ? r : ((r + k) % n + n) % n;
        out[r * columns + c] += kernel[k + reach] * field[rr * columns + cc];
      }
  return out;
}

// The radius' deviation at each grid point of one period: mean 0, Ra as asked (for a Gaussian
// field Ra = sqrt(2 / pi) of the standard deviation, the deviation is scaled to that).
std::vector<double> deviation_field(const Grid& g, double diameter, const Roughness& r) {
  std::mt19937_64 bits(r.seed ^ 0x7a11'5eed'0000'0003ull);
  std::vector<double> noise(static_cast<std::size_t>(g.around) * g.field_rows);
  for (double& x : noise) x = standard_normal_quantile(open_unit_interval(bits()));
  const double arc = pi * diameter / g.around;
  std::vector<double> h =
      smoothed(smoothed(noise, g.around, g.field_rows, true, arc, r.correlation_m), g.around,
               g.field_rows, false, g.row_pitch, r.correlation_m);
  double mean = 0.0, squares = 0.0;
  for (const double x : h) mean += x;
  mean /= static_cast<double>(h.size());
  for (double& x : h) squares += (x -= mean) * x;
  const double scale = r.ra_m / (std::sqrt(2.0 / pi) * std::sqrt(squares / h.size()));
  for (double& x : h) x *= scale;
  return h;
}

}  // namespace

std::size_t rough_roller_triangles(double diameter, int segments, double y_begin, double y_end,
                                   double period, double correlation_m) {
  const Grid g = grid_for(diameter, segments, y_begin, y_end, period, correlation_m);
  return 2 * static_cast<std::size_t>(g.around) *
         static_cast<std::size_t>(g.last_row - g.first_row);
}

TriangleMesh make_rough_roller(double diameter, int segments, double y_begin, double y_end,
                               double period, const Roughness& r) {
  const Grid g = grid_for(diameter, segments, y_begin, y_end, period, r.correlation_m);
  const std::vector<double> h = deviation_field(g, diameter, r);
  TriangleMesh mesh;
  mesh.name = "roller";
  const long rows = g.last_row - g.first_row + 1;
  for (long row = g.first_row; row <= g.last_row; ++row) {
    const long field_row = (row % g.field_rows + g.field_rows) % g.field_rows;
    const double y = std::clamp(row * g.row_pitch, y_begin, y_end);
    for (int k = 0; k < g.around; ++k) {
      const double phi = 2.0 * pi * k / g.around;
      const double radius = 0.5 * diameter + h[field_row * g.around + k];
      mesh.vertices.push_back({radius * std::cos(phi), y, radius * std::sin(phi)});
    }
  }
  const auto at = [&](long row, int k) {
    return static_cast<std::uint32_t>(row * g.around + (k % g.around));
  };
  // As make_roller: going round from +x towards +z is clockwise seen along +y.
  for (long row = 0; row + 1 < rows; ++row)
    for (int k = 0; k < g.around; ++k) {
      const std::uint32_t a0 = at(row, k), a1 = at(row + 1, k), b0 = at(row, k + 1),
                          b1 = at(row + 1, k + 1);
      mesh.triangles.push_back({a0, a1, b0});
      mesh.triangles.push_back({b0, a1, b1});
    }
  return mesh;
}

}  // namespace spreadsim::geometry
