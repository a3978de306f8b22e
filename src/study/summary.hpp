#pragma once
// The study's results in one table: per case its parameters, state and layer metrics, as
// summary.csv (one row per case) and summary.json.
#include <nlohmann/json.hpp>

#include "study/case_store.hpp"

namespace spreadsim::study {

// Layer metrics a summary carries for each finished case.
inline constexpr const char* summary_metrics[] = {"packing_fraction_mean", "packing_fraction_std", "mean_layer_height_um",
                                                  "coverage", "particles", "kinetic_energy_j", "wall_time_s", "particle_steps_per_s"};

nlohmann::json summarise(const StudyPlan& plan, const std::vector<StudyCase>& cases, const CaseStore& store);
void write_summary(const nlohmann::json& summary, const CaseStore& store);

}  // namespace spreadsim::study
