#pragma once
// The numbers and tables of a depth map's statistics (analysis::MapSummary), shared by the
// layer analysis of a particle state and the X-ray analysis of measured images, so that both
// report the same quantities under the same keys.
#include <filesystem>

#include <nlohmann/json.hpp>

#include "analysis/map_statistics.hpp"

namespace spreadsim::io {

// coverage, coverage_threshold_um, effective_depth_mean_um, effective_depth_mean_covered_um,
// psd_peak_wavelength_mm_total/_spreading/_transverse (null without power in the band),
// psd_band_per_mm, psd_sector_half_angle_deg, psd_hann_window.
nlohmann::json depth_statistics_metrics(const analysis::MapSummary& depth,
                                        const analysis::MapStatisticsSettings& settings);

// A PSD density in um^2 mm from m^3: P df is invariant, df [1/m] = 1e3 df [1/mm], and
// m^2 = 1e12 um^2.
inline constexpr double psd_um2_mm_per_m3 = 1e12 * 1e3;

// depth_cdf.csv (effective_depth_um,count,cdf) and depth_psd.csv (frequency_per_mm,
// total_um2_mm,spreading_um2_mm,transverse_um2_mm) in `folder`.
void write_depth_tables(const std::filesystem::path& folder, const analysis::MapSummary& depth);

}  // namespace spreadsim::io
