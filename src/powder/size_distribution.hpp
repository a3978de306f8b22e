#pragma once
// Log-normal particle size distributions (DESIGN.md section 3, "Powder"; paper.tex, "Powder model
// parameters"): the fit to D10/D50/D90, percentiles and mean diameters on a number or a volume
// basis, and truncation to a diameter range. Diameters in metres.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <random>
#include <span>
#include <string>
#include <vector>

namespace spreadsim::powder {

// What a percentile counts: particles (number) or their volume, which is what laser diffraction
// reports (ISO 13320). DEM particles are drawn by number.
enum class PercentileBasis { number, volume };
std::string basis_name(PercentileBasis basis);

// ln D ~ Normal(ln median_m, sigma_ln^2) over the particles (number basis).
struct LogNormalDistribution {
  double median_m = 0.0;
  double sigma_ln = 0.0;
};

// Hatch-Choate (Hatch & Choate 1929): weighting a log-normal by D^3 keeps sigma and moves the
// median to ln d50_volume = ln d50_number + 3 sigma^2.
double median_m(const LogNormalDistribution& distribution, PercentileBasis basis);
LogNormalDistribution from_median(double median_m, double sigma_ln, PercentileBasis basis);

// Diameter below which `fraction` (in (0, 1)) of the particles, or of their volume, lies.
double percentile_m(const LogNormalDistribution& distribution, double fraction,
                    PercentileBasis basis);

struct PercentilePoint {
  double fraction = 0.0;  // 0.1 for D10
  double diameter_m = 0.0;
};
std::string percentile_name(double fraction);  // "D10"

struct LogNormalFit {
  LogNormalDistribution distribution;  // number basis, whatever the basis of the points
  PercentileBasis basis = PercentileBasis::number;
  std::vector<PercentilePoint> given;
  std::vector<double> residual_ln;  // ln D_given - ln D_fitted, per point
  double residual_rms_ln() const;
};

// Least squares of ln D against the standard normal quantile of each point's fraction
// (ln D = ln median + sigma z), the fit DESIGN.md section 3 prescribes. Points in increasing
// fraction with strictly increasing diameters; at least two.
LogNormalFit fit_log_normal(std::span<const PercentilePoint> points, PercentileBasis basis);
LogNormalFit fit_d10_d50_d90(double d10_m, double d50_m, double d90_m, PercentileBasis basis);

// Diameters a sample keeps; those outside are drawn again, never clamped.
struct DiameterRange {
  double min_m = 0.0;
  double max_m = std::numeric_limits<double>::infinity();
};

// Share of the particles (number) or of their volume below min_m and above max_m.
struct ShareOutside {
  double below = 0.0;
  double above = 0.0;
};
ShareOutside share_outside(const LogNormalDistribution& distribution, const DiameterRange& range,
                           PercentileBasis basis);

// Percentile of the distribution truncated to `range`: what DiameterSampler draws.
double truncated_percentile_m(const LogNormalDistribution& distribution, const DiameterRange& range,
                              double fraction, PercentileBasis basis);

// Moment-ratio means D[p,q] = (E[D^p] / E[D^q])^(1/(p-q)) of the truncated distribution.
struct MeanDiameters {
  double number_mean_m = 0.0;           // D[1,0]
  double mean_volume_m = 0.0;           // D[3,0]: the particle of mean volume (mass per particle)
  double sauter_mean_m = 0.0;           // D[3,2]
  double volume_weighted_mean_m = 0.0;  // D[4,3]: the volume-based mean
};
MeanDiameters mean_diameters(const LogNormalDistribution& distribution, const DiameterRange& range);

// Percentile of a sample sorted in increasing order: linear between the midpoints of the
// cumulative weights (1 per particle, or D^3 for the volume basis).
double sample_percentile_m(std::span<const double> sorted_diameters_m, double fraction,
                           PercentileBasis basis);

// Diameters drawn from the distribution truncated to [min_m, max_m] by redrawing. The stream is
// std::mt19937_64 from an explicit seed (its output is fixed by the C++ standard) turned into
// diameters by this library's own inverse-CDF transform, so a seed gives the same diameters with
// any standard library (up to the last-bit rounding of the platform's log/exp/erfc).
class DiameterSampler {
 public:
  DiameterSampler(const LogNormalDistribution& distribution, double min_m, double max_m,
                  std::uint64_t seed);
  double next();
  std::vector<double> sample(std::size_t count);
  double acceptance() const { return acceptance_; }  // share of draws kept

 private:
  double ln_median_, sigma_ln_;
  DiameterRange range_;
  double acceptance_;
  std::mt19937_64 bits_;
};

}  // namespace spreadsim::powder
