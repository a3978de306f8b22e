#pragma once
// The files the actuator commands write: CSV tables for plotting and JSON with the numbers
// (snake_case keys with unit suffixes), into a folder that exists (an io::RunFolder).
#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "actuator/batch_fit.hpp"
#include "actuator/frequency_sweep.hpp"
#include "actuator/sampling.hpp"
#include "actuator/sine_fit.hpp"

namespace spreadsim::actuator {

nlohmann::json design_json(const ActuatorDesign& design);
nlohmann::json force_json(const ActuatorDesign& design, const ForceSweep& sweep);
nlohmann::json fit_json(const SineFit& fit);
nlohmann::json sampling_json(const SineWave& wave, const EncoderModel& encoder,
                             const SamplingErrors& errors);

// force_vs_frequency.csv (frequency_hz, force_n_<set>..., best_set) and spring_sets.json.
void write_force_report(const std::filesystem::path& folder, const ActuatorDesign& design,
                        const ForceSweep& sweep);
// reach.csv (frequency_hz, reach_<limit>_um_<set>..., best per limit), reach.json and, with
// measurements, reach_vs_measured.csv.
void write_reach_report(const std::filesystem::path& folder, const ActuatorDesign& design,
                        const ReachSweep& sweep, const std::vector<ReachAtMeasurement>& measured);
// sampling.json and trace.csv (time_s, position_um: the samples as the encoder reports them).
void write_sampling_report(const std::filesystem::path& folder, const SineWave& wave,
                           const EncoderModel& encoder, const SamplingErrors& errors,
                           const Trace& samples);
// fit.json and fit.csv (time_s, position_um, fit_um, residual_um).
void write_fit_report(const std::filesystem::path& folder, const Trace& trace, const SineFit& fit);
// validation_table.csv (the study's columns plus the fit's) and fits.json.
void write_batch_report(const std::filesystem::path& folder, const std::vector<BatchFit>& fits);

}  // namespace spreadsim::actuator
