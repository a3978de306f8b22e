#include "io/layer_report.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>

#include "core/error.hpp"
#include "io/heatmap_png.hpp"

namespace spreadsim::io {
namespace {

constexpr double um = 1e6, mm = 1e3;

nlohmann::json finite_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

class CsvFile {
 public:
  CsvFile(const std::filesystem::path& file, const char* header) : file_(file), out_(file) {
    if (!out_) throw Error(file.string() + ": cannot write");
    out_ << header << "\n";
  }
  void row(std::initializer_list<double> values) {
    bool first = true;
    for (const double v : values) {
      std::snprintf(buffer_, sizeof buffer_, first ? "%.9g" : ",%.9g", v);
      out_ << buffer_;
      first = false;
    }
    out_ << "\n";
  }
  ~CsvFile() noexcept(false) {
    out_.close();
    if (!out_ && std::uncaught_exceptions() == 0) throw Error(file_.string() + ": write failed");
  }

 private:
  std::filesystem::path file_;
  std::ofstream out_;
  char buffer_[40];
};

void write_field_csv(const std::filesystem::path& folder, const analysis::PackingField& f) {
  CsvFile csv(folder / "packing_field.csv", "x_mm,y_mm,bin_height_um,packing_fraction");
  const auto& h = f.bin_height;
  for (std::size_t iy = 0; iy < h.ny; ++iy)
    for (std::size_t ix = 0; ix < h.nx; ++ix)
      csv.row({h.centre_x(ix) * mm, h.centre_y(iy) * mm, h.at(ix, iy) * um,
               f.packing_fraction.at(ix, iy)});
}

void write_maps_csv(const std::filesystem::path& folder, const analysis::LayerQuality& q) {
  CsvFile csv(folder / "effective_depth.csv",
              "x_mm,y_mm,effective_depth_um,top_surface_um,packing_fraction");
  const auto& d = q.effective_depth;
  for (std::size_t iy = 0; iy < d.ny; ++iy)
    for (std::size_t ix = 0; ix < d.nx; ++ix)
      csv.row({d.centre_x(ix) * mm, d.centre_y(iy) * mm, d.at(ix, iy) * um,
               q.top_surface.at(ix, iy) * um, q.packing_map.at(ix, iy)});
}

void write_distribution_csv(const std::filesystem::path& folder, const analysis::Distribution& d) {
  CsvFile csv(folder / "depth_cdf.csv", "effective_depth_um,count,cdf");
  for (std::size_t k = 0; k < d.upper_edge.size(); ++k)
    csv.row({d.upper_edge[k] * um, static_cast<double>(d.count[k]), d.cumulative[k]});
}

void write_spectrum_csv(const std::filesystem::path& folder, const analysis::RadialSpectrum& s) {
  // Densities in um^2 mm: P df is invariant, df [1/m] = 1e3 df [1/mm], and m^2 = 1e12 um^2.
  constexpr double density_scale = 1e12 * 1e3;
  CsvFile csv(folder / "depth_psd.csv",
              "frequency_per_mm,total_um2_mm,spreading_um2_mm,transverse_um2_mm");
  for (std::size_t k = 0; k < s.frequency.size(); ++k)
    csv.row({s.frequency[k] / mm, s.total[k] * density_scale, s.spreading[k] * density_scale,
             s.transverse[k] * density_scale});
}

void write_pictures(const std::filesystem::path& folder, const analysis::LayerQuality& q) {
  write_heatmap_png(folder / "layer_top.png", q.top_surface,
                    {"Top surface of the layer", "height above substrate [um]", um});
  HeatmapStyle packing{"Packing fraction per bin", "packing fraction [-]", 1.0};
  packing.min = 0.0;
  write_heatmap_png(folder / "packing_field.png", q.field.packing_fraction, packing);
  write_heatmap_png(folder / "effective_depth.png", q.effective_depth,
                    {"Effective depth (simulated X-ray)", "effective depth [um]", um});
}

}  // namespace

nlohmann::json layer_metrics(const analysis::LayerQuality& q, const analysis::LayerAnalysisSettings& s) {
  const auto& f = q.field;
  const auto& w = s.window;
  return {
      {"packing_fraction_mean", f.mean},
      {"packing_fraction_std", f.std},
      {"packing_fraction_min", f.min},
      {"packing_fraction_max", f.max},
      {"mean_layer_height_um", f.mean_layer_height_m * um},
      {"bins", {f.bin_height.nx, f.bin_height.ny}},
      {"bin_size_um", {f.bin_height.pixel_x_m * um, f.bin_height.pixel_y_m * um}},
      {"voxel_um", s.packing.voxel_m * um},
      {"pixel_um", {q.effective_depth.pixel_x_m * um, q.effective_depth.pixel_y_m * um}},
      {"coverage", q.depth_statistics.coverage},
      {"coverage_threshold_um", s.coverage_threshold_m * um},
      {"effective_depth_mean_um", q.depth_statistics.mean * um},
      {"effective_depth_mean_covered_um", q.depth_statistics.mean_covered * um},
      {"effective_depth_variance_um2", q.depth_statistics.variance * um * um},
      {"layer_thickness_um", q.layer_thickness_m * um},
      {"packing_map_mean", q.layer_thickness_m > 0 ? q.depth_statistics.mean / q.layer_thickness_m : 0.0},
      {"psd_peak_wavelength_mm_total", finite_or_null(q.peak_wavelength_total_m * mm)},
      {"psd_peak_wavelength_mm_spreading", finite_or_null(q.peak_wavelength_spreading_m * mm)},
      {"psd_peak_wavelength_mm_transverse", finite_or_null(q.peak_wavelength_transverse_m * mm)},
      {"psd_band_per_mm", {s.band_min_per_m / mm, s.band_max_per_m / mm}},
      {"psd_sector_half_angle_deg", s.sector_half_angle_deg},
      {"psd_hann_window", s.hann_window},
      {"window_mm", {w.x0 * mm, w.x1 * mm, w.y0 * mm, w.y1 * mm}},
      {"substrate_z_mm", w.substrate_z * mm},
      {"periodic_width_mm", w.periodic_width * mm}};
}

void write_layer_report(const std::filesystem::path& folder, const analysis::LayerQuality& q,
                        const analysis::LayerAnalysisSettings& s, nlohmann::json extra) {
  nlohmann::json metrics = layer_metrics(q, s);
  if (extra.is_object()) metrics.update(extra);
  {
    std::ofstream out(folder / "layer.json");
    out << metrics.dump(2) << "\n";
    if (!out) throw Error((folder / "layer.json").string() + ": write failed");
  }
  write_field_csv(folder, q.field);
  write_maps_csv(folder, q);
  write_distribution_csv(folder, q.depth_distribution);
  write_spectrum_csv(folder, q.depth_spectrum);
  write_pictures(folder, q);
}

}  // namespace spreadsim::io
