#include "io/map_report.hpp"

#include "io/report_files.hpp"

namespace spreadsim::io {
namespace {

constexpr double um = 1e6, mm = 1e3;

void write_distribution_csv(const std::filesystem::path& file, const analysis::Distribution& d) {
  CsvFile csv(file, "effective_depth_um,count,cdf");
  for (std::size_t k = 0; k < d.upper_edge.size(); ++k)
    csv.row({d.upper_edge[k] * um, static_cast<double>(d.count[k]), d.cumulative[k]});
}

void write_spectrum_csv(const std::filesystem::path& file, const analysis::RadialSpectrum& s) {
  CsvFile csv(file, "frequency_per_mm,total_um2_mm,spreading_um2_mm,transverse_um2_mm");
  for (std::size_t k = 0; k < s.frequency.size(); ++k)
    csv.row({s.frequency[k] / mm, s.total[k] * psd_um2_mm_per_m3,
             s.spreading[k] * psd_um2_mm_per_m3, s.transverse[k] * psd_um2_mm_per_m3});
}

}  // namespace

nlohmann::json depth_statistics_metrics(const analysis::MapSummary& d,
                                        const analysis::MapStatisticsSettings& s) {
  return {
      {"coverage", d.statistics.coverage},
      {"coverage_threshold_um", s.coverage_threshold_m * um},
      {"effective_depth_mean_um", d.statistics.mean * um},
      {"effective_depth_mean_covered_um", d.statistics.mean_covered * um},
      {"psd_peak_wavelength_mm_total", finite_or_null(d.peak_wavelength_total_m * mm)},
      {"psd_peak_wavelength_mm_spreading", finite_or_null(d.peak_wavelength_spreading_m * mm)},
      {"psd_peak_wavelength_mm_transverse", finite_or_null(d.peak_wavelength_transverse_m * mm)},
      {"psd_band_per_mm", {s.band_min_per_m / mm, s.band_max_per_m / mm}},
      {"psd_sector_half_angle_deg", s.sector_half_angle_deg},
      {"psd_hann_window", s.hann_window}};
}

void write_depth_tables(const std::filesystem::path& folder, const analysis::MapSummary& depth) {
  write_distribution_csv(folder / "depth_cdf.csv", depth.distribution);
  write_spectrum_csv(folder / "depth_psd.csv", depth.spectrum);
}

}  // namespace spreadsim::io
