#pragma once
// Writes a layer analysis to a folder: layer.json (the numbers), CSV tables of the field, the
// maps, the CDF and the PSD, and PNG pictures of the top surface, the packing field and the
// effective depth.
#include <filesystem>

#include <nlohmann/json.hpp>

#include "analysis/layer_quality.hpp"

namespace spreadsim::io {

// The numbers of layer.json (snake_case keys with unit suffixes; NaN wavelengths are null).
nlohmann::json layer_metrics(const analysis::LayerQuality& quality,
                             const analysis::LayerAnalysisSettings& settings);

// Writes layer.json, packing_field.csv, effective_depth.csv, depth_cdf.csv, depth_psd.csv,
// layer_top.png, packing_field.png and effective_depth.png into `folder` (which must exist).
void write_layer_report(const std::filesystem::path& folder, const analysis::LayerQuality& quality,
                        const analysis::LayerAnalysisSettings& settings, nlohmann::json extra = {});

}  // namespace spreadsim::io
