#pragma once
// The study's results in one table: per case its parameters, state and layer metrics, as
// summary.csv (one row per case) and summary.json.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "study/case_store.hpp"

namespace spreadsim::study {

// Layer metrics a summary carries for each finished case.
inline constexpr const char* summary_metrics[] = {"packing_fraction_mean",
                                                  "packing_fraction_std",
                                                  "mean_layer_height_um",
                                                  "coverage",
                                                  "effective_depth_mean_um",
                                                  "psd_peak_wavelength_mm_total",
                                                  "psd_peak_wavelength_mm_spreading",
                                                  "psd_peak_wavelength_mm_transverse",
                                                  "particles",
                                                  "kinetic_energy_j",
                                                  "wall_time_s",
                                                  "particle_steps_per_s"};
// An actuator-driven roller's set and amplitudes (target, without powder, achieved: the run's
// metrics), in columns of their own where some case has them.
inline constexpr const char* summary_actuator[] = {
    "actuator_spring_set", "actuator_target_amplitude_um", "actuator_free_amplitude_um",
    "actuator_amplitude_um"};
// What a spreading case's resolved scenario says of its tool's motion, in summary columns:
// kinematics_type, frequency_hz, amplitude_mm and amplitude_um (transverse), amplitude_deg
// (angular), rpm (counter-rotation), traverse_velocity_mm_s; and wavelength_mm, the peak of the
// layer's total PSD, so that `xray fit-wavelength summary.csv` reads the study as it is.
inline constexpr const char* summary_motion[] = {
    "kinematics_type", "frequency_hz", "amplitude_mm",           "amplitude_um",
    "amplitude_deg",   "rpm",          "traverse_velocity_mm_s", "wavelength_mm"};

// Those columns of one finished case, from its metrics.json (which holds its resolved
// scenario); a transverse oscillation with further [[kinematics.terms]] has no wavelength_mm.
nlohmann::json motion_columns(const nlohmann::json& metrics);
// Every parameter key any case of `cases` (summary.json's rows) sets, sorted: summary.csv's
// parameter columns (listed cases may set different keys; a case without one leaves it empty).
std::vector<std::string> parameter_keys(const nlohmann::json& cases);

nlohmann::json summarise(const StudyPlan& plan, const std::vector<StudyCase>& cases,
                         const CaseStore& store);
void write_summary(const nlohmann::json& summary, const CaseStore& store);

}  // namespace spreadsim::study
