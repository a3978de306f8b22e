#pragma once
// The layers of a multi-layer spread, each judged when its relax ends: the stack over the
// evaluation window measured from the plate (wherever it lies then), and the solid each layer
// added to it, the number published multi-layer studies follow from layer to layer.
#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/layer_quality.hpp"

namespace spreadsim::process {

// Solid volume of the spheres whose centre lies over the window, per unit of its area: the
// thickness the stack would have at packing 1 [m].
double solid_thickness(const std::vector<analysis::Sphere>& spheres,
                       const analysis::LayerWindow& window);

// One row of layers.csv: layer (from 1), time_s, plate_z_um, the stack's packing-fraction mean
// and standard deviation, mean height above the plate and coverage (from `quality`), and its
// solid thickness.
nlohmann::json stack_row(int layer, double time_s, const std::vector<analysis::Sphere>& spheres,
                         const analysis::LayerQuality& quality,
                         const analysis::LayerAnalysisSettings& settings);

// The rows with what each layer added: deposited_solid_um (its solid thickness less the row
// before's) and deposit_packing (that over the layer's nominal thickness: the gap for the first,
// the plate's lowering after).
std::vector<nlohmann::json> with_deposits(std::vector<nlohmann::json> rows, double gap_m,
                                          double layer_thickness_m);

// layers.csv: one row per layer, the columns of stack_row and with_deposits.
void write_layers_csv(const std::filesystem::path& file, const std::vector<nlohmann::json>& rows);

}  // namespace spreadsim::process
