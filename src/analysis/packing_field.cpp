#include "analysis/packing_field.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/error.hpp"

namespace spreadsim::analysis {
namespace {

void check(const LayerWindow& w, const PackingFieldSettings& s) {
  if (!(w.x1 > w.x0) || !(w.y1 > w.y0)) throw Error("evaluation window is empty or inverted");
  if (!(s.bin_m > 0.0) || !(s.voxel_m > 0.0)) throw Error("bin and voxel sizes must be positive");
  if (s.voxel_m > s.bin_m) throw Error("voxel size must not exceed the bin size");
}

long first_centre_at_or_above(double lo, double begin, double step) {
  return static_cast<long>(std::ceil((lo - begin) / step - 0.5));
}
long last_centre_at_or_below(double hi, double begin, double step) {
  return static_cast<long>(std::floor((hi - begin) / step - 0.5));
}

Map2D bin_heights(const std::vector<Sphere>& spheres, const LayerWindow& w, std::size_t nx,
                  std::size_t ny) {
  Map2D heights(nx, ny, w.length() / static_cast<double>(nx), w.width() / static_cast<double>(ny),
                w.x0, w.y0);
  for (const Sphere& s : spheres) {
    double y = s.centre.y;
    if (w.periodic_width > 0.0) y -= w.periodic_width * std::floor((y - w.y0) / w.periodic_width);
    if (s.centre.x < w.x0 || s.centre.x >= w.x1 || y < w.y0 || y >= w.y1) continue;
    const auto ix =
        std::min(nx - 1, static_cast<std::size_t>((s.centre.x - w.x0) / heights.pixel_x_m));
    const auto iy = std::min(ny - 1, static_cast<std::size_t>((y - w.y0) / heights.pixel_y_m));
    heights.at(ix, iy) = std::max(heights.at(ix, iy), s.centre.z + s.radius - w.substrate_z);
  }
  return heights;
}

// Voxel occupancy of one row of bins along y (one bin long in x), from the substrate up to the
// mean layer height. Voxels are aligned with the bin edges, so none straddles two bins; the top
// voxel layer is cut at the mean height and sampled at the middle of what remains of it. A voxel
// covered by two overlapping spheres counts once.
class VoxelStrip {
 public:
  VoxelStrip(double x_begin, const Map2D& bins, std::size_t per_bin_x, std::size_t per_bin_y,
             double voxel_z, double z_begin, double height)
      : x_begin_(x_begin),
        y_begin_(bins.origin_y_m),
        z_begin_(z_begin),
        vx_(bins.pixel_x_m / static_cast<double>(per_bin_x)),
        vy_(bins.pixel_y_m / static_cast<double>(per_bin_y)),
        vz_(voxel_z),
        nx_(per_bin_x),
        ny_(per_bin_y * bins.ny),
        rows_per_bin_(per_bin_y) {
    full_layers_ = static_cast<std::size_t>(std::floor(height / vz_));
    top_fraction_ = height / vz_ - static_cast<double>(full_layers_);
    nz_ = full_layers_ + (top_fraction_ > 1e-9 ? 1 : 0);
    occupied_.assign(nx_ * ny_ * nz_, 0);
  }

  void add(const Sphere& s) {
    const double r = s.radius;
    const long ix0 = std::max(0L, first_centre_at_or_above(s.centre.x - r, x_begin_, vx_));
    const long iy0 = std::max(0L, first_centre_at_or_above(s.centre.y - r, y_begin_, vy_));
    const long ix1 = std::min(static_cast<long>(nx_) - 1,
                              last_centre_at_or_below(s.centre.x + r, x_begin_, vx_));
    const long iy1 = std::min(static_cast<long>(ny_) - 1,
                              last_centre_at_or_below(s.centre.y + r, y_begin_, vy_));
    for (long iy = iy0; iy <= iy1; ++iy)
      for (long ix = ix0; ix <= ix1; ++ix) {
        const double dx = x_begin_ + (static_cast<double>(ix) + 0.5) * vx_ - s.centre.x;
        const double dy = y_begin_ + (static_cast<double>(iy) + 0.5) * vy_ - s.centre.y;
        const double h2 = r * r - dx * dx - dy * dy;
        if (h2 <= 0.0) continue;
        const double half = std::sqrt(h2);
        mark_column(static_cast<std::size_t>(ix), static_cast<std::size_t>(iy),
                    s.centre.z - half - z_begin_, s.centre.z + half - z_begin_);
      }
  }

  // Occupied volume inside bin `bin_y` of the strip.
  double bin_volume(std::size_t bin_y) const {
    double layers = 0.0;
    for (std::size_t k = 0; k < nz_; ++k) {
      std::size_t count = 0;
      for (std::size_t iy = bin_y * rows_per_bin_; iy < (bin_y + 1) * rows_per_bin_; ++iy)
        for (std::size_t ix = 0; ix < nx_; ++ix) count += occupied_[index(ix, iy, k)];
      layers += static_cast<double>(count) * (k < full_layers_ ? 1.0 : top_fraction_);
    }
    return layers * vx_ * vy_ * vz_;
  }

 private:
  std::size_t index(std::size_t ix, std::size_t iy, std::size_t k) const {
    return (k * ny_ + iy) * nx_ + ix;
  }
  double layer_centre(std::size_t k) const {
    return k < full_layers_ ? (static_cast<double>(k) + 0.5) * vz_
                            : (static_cast<double>(full_layers_) + 0.5 * top_fraction_) * vz_;
  }
  void mark_column(std::size_t ix, std::size_t iy, double z_lo, double z_hi) {
    const long k0 = std::max(0L, first_centre_at_or_above(z_lo, 0.0, vz_));
    for (std::size_t k = static_cast<std::size_t>(k0); k < nz_; ++k) {
      const double zc = layer_centre(k);
      if (zc > z_hi) break;
      if (zc >= z_lo) occupied_[index(ix, iy, k)] = 1;
    }
  }

  double x_begin_, y_begin_, z_begin_, vx_, vy_, vz_;
  std::size_t nx_, ny_, rows_per_bin_, nz_ = 0, full_layers_ = 0;
  double top_fraction_ = 0.0;
  std::vector<std::uint8_t> occupied_;
};

void summarise(PackingField& f) {
  const auto& v = f.packing_fraction.values;
  double sum = 0.0, sum_squares = 0.0;
  for (const double x : v) {
    sum += x;
    sum_squares += x * x;
  }
  const double n = static_cast<double>(v.size());
  f.mean = sum / n;
  f.std = std::sqrt(std::max(0.0, sum_squares / n - f.mean * f.mean));
  f.min = *std::min_element(v.begin(), v.end());
  f.max = *std::max_element(v.begin(), v.end());
}

}  // namespace

std::size_t bin_count(double length, double requested_size) {
  return std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(length / requested_size)));
}

PackingField compute_packing_field(const std::vector<Sphere>& spheres, const LayerWindow& w,
                                   const PackingFieldSettings& s) {
  check(w, s);
  const std::size_t nx = bin_count(w.length(), s.bin_m), ny = bin_count(w.width(), s.bin_m);
  PackingField field;
  field.bin_height = bin_heights(spheres, w, nx, ny);
  const Map2D& bins = field.bin_height;
  field.packing_fraction = Map2D(nx, ny, bins.pixel_x_m, bins.pixel_y_m, w.x0, w.y0);
  double height_sum = 0.0;
  for (const double h : bins.values) height_sum += h;
  const double height = height_sum / static_cast<double>(bins.size());
  field.mean_layer_height_m = height;
  if (height <= 0.0) {  // nothing on the substrate: packing fraction zero everywhere
    summarise(field);
    return field;
  }

  const std::size_t per_bin_x = bin_count(bins.pixel_x_m, s.voxel_m);
  const std::size_t per_bin_y = bin_count(bins.pixel_y_m, s.voxel_m);
  const std::vector<Sphere> all = with_periodic_images(spheres, w);
  // Spheres by the strips their x-extent touches, so each strip rasterises only its own.
  std::vector<std::vector<std::size_t>> by_strip(nx);
  for (std::size_t k = 0; k < all.size(); ++k) {
    const Sphere& sp = all[k];
    if (sp.centre.z - sp.radius >= w.substrate_z + height) continue;
    const double lo = (sp.centre.x - sp.radius - w.x0) / bins.pixel_x_m;
    const double hi = (sp.centre.x + sp.radius - w.x0) / bins.pixel_x_m;
    if (hi < 0.0 || lo >= static_cast<double>(nx)) continue;
    const auto first = static_cast<std::size_t>(std::max(0.0, std::floor(lo)));
    const auto last = std::min(nx - 1, static_cast<std::size_t>(std::max(0.0, std::floor(hi))));
    for (std::size_t ix = first; ix <= last; ++ix) by_strip[ix].push_back(k);
  }
  const double bin_volume = bins.pixel_x_m * bins.pixel_y_m * height;
  for (std::size_t ix = 0; ix < nx; ++ix) {
    VoxelStrip strip(w.x0 + static_cast<double>(ix) * bins.pixel_x_m, bins, per_bin_x, per_bin_y,
                     s.voxel_m, w.substrate_z, height);
    for (const std::size_t k : by_strip[ix]) strip.add(all[k]);
    for (std::size_t iy = 0; iy < ny; ++iy)
      field.packing_fraction.at(ix, iy) = strip.bin_volume(iy) / bin_volume;
  }
  summarise(field);
  return field;
}

}  // namespace spreadsim::analysis
