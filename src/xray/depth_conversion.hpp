#pragma once
// Transmission T to effective depth h (the thickness of fully dense material that transmits T)
// and back. A monochromatic beam gives Beer-Lambert, h = -ln T / mu. A polychromatic beam
// hardens as it passes, so -ln T grows less than linearly with h; a calibration curve (foils of
// known thickness) captures that. Both are one rule here: h piecewise linear in the optical depth
// -ln T through nodes starting at (T = 1, h = 0), continued past the deepest node with its last
// segment; Beer-Lambert is the single segment of slope 1 / mu. A known spectrum gives the curve
// itself: T(h) = sum_E w(E) exp(-mu(E) h) / sum_E w(E), tabulated densely.
#include <filesystem>
#include <string>
#include <vector>

namespace spreadsim::xray {

struct CalibrationPoint {
  double transmission = 1.0;  // in (0, 1]
  double depth_m = 0.0;
};
// Columns transmission,effective_depth_um; depth must grow as transmission falls.
std::vector<CalibrationPoint> read_calibration(const std::filesystem::path& file);

// One energy of a polychromatic beam: the powder's attenuation there and its share of the signal.
struct SpectralShare {
  double attenuation_per_m = 0.0;
  double weight = 0.0;
};

class DepthConversion {
 public:
  static DepthConversion beer_lambert(double attenuation_per_m);
  // The curve of a beam of these shares (weights >= 0, some > 0; attenuations positive). Nodes
  // run to 50 attenuation lengths of the least attenuated energy, where the curve's slope has
  // become that energy's, so the last segment continues it.
  static DepthConversion polychromatic(const std::vector<SpectralShare>& shares);
  // `source` names the curve in errors. Adds (1, 0) when absent. Throws for T outside (0, 1],
  // negative depth, or a curve that is not strictly monotone.
  static DepthConversion calibration(std::vector<CalibrationPoint> points,
                                     const std::string& source);

  double depth_m(double transmission) const;  // T in (0, 1]
  double transmission(double depth_m) const;  // depth >= 0
  // Deeper than the curve's deepest point, so extrapolated; never for Beer-Lambert.
  bool extrapolated(double transmission) const;
  bool is_calibration() const { return calibrated_; }

 private:
  DepthConversion(std::vector<double> optical_depth, std::vector<double> depth_m, bool calibrated)
      : optical_depth_(std::move(optical_depth)),
        depth_m_(std::move(depth_m)),
        calibrated_(calibrated) {}
  std::vector<double> optical_depth_, depth_m_;  // nodes, both strictly increasing from 0
  bool calibrated_ = false;
};

}  // namespace spreadsim::xray
