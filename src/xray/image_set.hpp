#pragma once
// Sets of X-ray images: a manifest of image pairs with the parameters each layer was spread with,
// grouped into parameter sets whose repeats are summarised together, as the study averages its
// CDFs and PSDs over repeated layers (paper.tex, "Experimental Results").
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "analysis/map_statistics.hpp"

namespace spreadsim::xray {

// One image pair of a manifest. Paths are resolved against the manifest's folder.
struct ManifestRow {
  std::string where;  // file:line, for errors
  std::filesystem::path powder, bare;
  std::optional<std::filesystem::path> dark;
  std::optional<double> frequency_hz, amplitude_um, traverse_velocity_mm_s;
  double nominal_thickness_um = 0.0;
  std::string repeat;
};

// Columns powder, bare, nominal_thickness_um and repeat; optional dark, frequency_hz,
// amplitude_um, traverse_velocity_mm_s (a column may be absent or a cell empty). Throws naming
// file and line for a missing image, a bad number, or a repeat given twice in one set.
std::vector<ManifestRow> read_image_manifest(const std::filesystem::path& file);

// The rows that share frequency, amplitude, traverse velocity and nominal thickness, in the order
// the manifest first names each set.
struct ParameterSet {
  std::string name;               // set_01, set_02, ...
  std::vector<std::size_t> rows;  // into the manifest
};
std::vector<ParameterSet> parameter_sets(const std::vector<ManifestRow>& rows);

// A set's depth statistics from its repeats' maps and spectra, under the keys of one map's: the
// coverage, means and distribution of every pixel of every repeat (each pixel weighs the same),
// the radial spectrum averaged ring by ring and the peak wavelengths of that mean. Throws naming
// the set when the repeats' rings differ (images of another size or pixel).
analysis::MapSummary summarise_set(const std::string& set_name,
                                   const std::vector<const analysis::Map2D*>& depth_maps,
                                   const std::vector<const analysis::RadialSpectrum*>& spectra,
                                   const analysis::MapStatisticsSettings& settings);

}  // namespace spreadsim::xray
