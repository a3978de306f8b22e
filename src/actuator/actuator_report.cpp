#include "actuator/actuator_report.hpp"

#include <fstream>
#include <limits>
#include <optional>

#include "actuator/csv_writer.hpp"
#include "core/error.hpp"
#include "motion/equivalence.hpp"

namespace spreadsim::actuator {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Values are SI inside; dividing by the unit gives the number in the unit of the key.
constexpr double kMicrometre = 1e-6, kMillimetre = 1e-3, kGram = 1e-3, kNewtonPerMillimetre = 1e3;

void write_json(const fs::path& file, const json& value) {
  std::ofstream out(file);
  out << value.dump(2) << "\n";
  out.close();
  if (!out) throw Error(file.string() + ": write failed");
}

json band_json(const FrequencyBand& band) {
  return json::array({band.low_hz, band.high_hz});
}

json optional_band_json(const std::optional<FrequencyBand>& band) {
  return band ? band_json(*band) : json(nullptr);
}

json bands_json(const std::vector<FrequencyBand>& bands) {
  json list = json::array();
  for (const auto& b : bands) list.push_back(band_json(b));
  return list;
}

json optional_number_json(const std::optional<double>& value, double unit = 1.0) {
  return value ? json(*value / unit) : json(nullptr);
}

json set_json(const SpringSet& set, const SetSummary& s) {
  return {{"name", set.name},
          {"description", set.description},
          {"stiffness_n_mm", s.stiffness_n_m / kNewtonPerMillimetre},
          {"natural_frequency_hz", s.natural_frequency_hz},
          {"minimum_force_frequency_hz", s.minimum_force_frequency_hz},
          {"minimum_force_n", s.minimum_force_n},
          {"preload_mm", set.preload_m / kMillimetre},
          {"preload_force_n", s.preload_force_n},
          {"damping_n_s_m", set.damping_n_s_m},
          {"amplitude_limit_um", s.amplitude_limit_m / kMicrometre},
          {"band_continuous_hz", optional_band_json(s.continuous_band)},
          {"band_intermittent_hz", optional_band_json(s.intermittent_band)}};
}

std::vector<std::string> per_set_columns(const ActuatorDesign& design, const std::string& prefix) {
  std::vector<std::string> columns;
  for (const auto& set : design.sets) columns.push_back(prefix + set.name);
  return columns;
}

std::vector<std::string> joined(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

void write_reach_table(const fs::path& file, const ActuatorDesign& design, const ReachSweep& s) {
  auto header = joined(joined({"frequency_hz"}, per_set_columns(design, "reach_continuous_um_")),
                       per_set_columns(design, "reach_intermittent_um_"));
  header = joined(header, {"best_continuous_um", "best_continuous_set", "best_intermittent_um",
                           "best_intermittent_set"});
  CsvWriter csv(file, header);
  for (std::size_t j = 0; j < s.frequencies_hz.size(); ++j) {
    csv.number(s.frequencies_hz[j]);
    for (const auto* curves : {&s.continuous, &s.intermittent})
      for (const auto& row : curves->reach_m) csv.number(row[j] / kMicrometre);
    for (const auto* curves : {&s.continuous, &s.intermittent})
      csv.number(curves->best_m[j] / kMicrometre).text(design.sets[curves->best_set[j]].name);
    csv.end_row();
  }
}

void write_measured_table(const fs::path& file, const ActuatorDesign& design,
                          const std::vector<ReachAtMeasurement>& rows) {
  CsvWriter csv(file, {"f_target_hz", "f_real_hz", "a_target_um", "a_real_um",
                       "reach_continuous_um", "best_continuous_set", "reach_intermittent_um",
                       "best_intermittent_set", "target_within_continuous_reach"});
  for (const auto& r : rows) {
    const auto& m = r.measured;
    csv.number(m.target_frequency_hz).number(m.measured_frequency_hz);
    csv.number(m.target_amplitude_m / kMicrometre).number(m.measured_amplitude_m / kMicrometre);
    csv.number(r.reach_continuous_m / kMicrometre).text(design.sets[r.best_continuous_set].name);
    csv.number(r.reach_intermittent_m / kMicrometre)
        .text(design.sets[r.best_intermittent_set].name);
    csv.text(m.target_amplitude_m <= r.reach_continuous_m ? "true" : "false").end_row();
  }
}

}  // namespace

json design_json(const ActuatorDesign& design) {
  return {{"spring_sets_file", design.source},
          {"moving_mass_g", design.moving_mass_kg / kGram},
          {"continuous_force_n", design.motor.continuous_force_n},
          {"intermittent_force_n", design.motor.intermittent_force_n},
          {"stroke_mm", design.motor.stroke_m / kMillimetre}};
}

json force_json(const ActuatorDesign& design, const ForceSweep& sweep) {
  json j = design_json(design);
  j["amplitude_um"] = sweep.amplitude_m / kMicrometre;
  j["frequency_range_hz"] = {sweep.frequencies_hz.front(), sweep.frequencies_hz.back()};
  j["spring_sets"] = json::array();
  for (std::size_t i = 0; i < design.sets.size(); ++i)
    j["spring_sets"].push_back(set_json(design.sets[i], sweep.sets[i]));
  j["covered_continuous_hz"] = bands_json(sweep.covered_continuous);
  j["covered_intermittent_hz"] = bands_json(sweep.covered_intermittent);
  j["best_set_runs"] = json::array();
  for (const auto& run : best_set_runs(sweep.frequencies_hz, sweep.best_set))
    j["best_set_runs"].push_back(
        {{"set", design.sets[run.set].name}, {"from_hz", run.from_hz}, {"to_hz", run.to_hz}});
  return j;
}

json fit_json(const SineFit& f) {
  return {{"frequency_hz", f.frequency_hz},
          {"frequency_std_hz", f.frequency_std_hz},
          {"amplitude_um", f.amplitude_m / kMicrometre},
          {"amplitude_std_um", f.amplitude_std_m / kMicrometre},
          {"phase_rad", f.phase_rad},
          {"phase_std_rad", f.phase_std_rad},
          {"offset_um", f.offset_m / kMicrometre},
          {"offset_std_um", f.offset_std_m / kMicrometre},
          {"residual_rms_um", f.residual_rms_m / kMicrometre},
          {"surface_speed_mm_s",
           motion::transverse_surface_speed(f.frequency_hz, f.amplitude_m) / kMillimetre},
          {"start_frequency_hz", f.start_frequency_hz},
          {"samples", f.samples}};
}

json sampling_json(const SineWave& wave, const EncoderModel& encoder, const SamplingErrors& e) {
  return {{"frequency_hz", wave.frequency_hz},
          {"amplitude_um", wave.amplitude_m / kMicrometre},
          {"phase_rad", wave.phase_rad},
          {"rate_sa_s", encoder.rate_sa_s},
          {"resolution_um", encoder.resolution_m / kMicrometre},
          {"noise_um", encoder.noise_m / kMicrometre},
          {"seed", encoder.seed},
          {"surface_speed_mm_s",
           motion::transverse_surface_speed(wave.frequency_hz, wave.amplitude_m) / kMillimetre},
          {"samples_per_period", e.samples_per_period},
          {"zero_order_hold_worst_um", e.zero_order_hold_worst_m / kMicrometre},
          {"linear_interpolation_worst_um", e.linear_interpolation_worst_m / kMicrometre},
          {"zero_order_hold_lag_deg", e.zero_order_hold_lag_deg},
          {"quantisation_worst_um", e.quantisation_worst_m / kMicrometre}};
}

void write_force_report(const fs::path& folder, const ActuatorDesign& design, const ForceSweep& s) {
  {
    CsvWriter csv(
        folder / "force_vs_frequency.csv",
        joined(joined({"frequency_hz"}, per_set_columns(design, "force_n_")), {"best_set"}));
    for (std::size_t j = 0; j < s.frequencies_hz.size(); ++j) {
      csv.number(s.frequencies_hz[j]);
      for (const auto& row : s.force_n) csv.number(row[j]);
      csv.text(design.sets[s.best_set[j]].name).end_row();
    }
  }
  write_json(folder / "spring_sets.json", force_json(design, s));
}

void write_reach_report(const fs::path& folder, const ActuatorDesign& design, const ReachSweep& s,
                        const std::vector<ReachAtMeasurement>& measured) {
  write_reach_table(folder / "reach.csv", design, s);
  json j = design_json(design);
  j["spring_sets"] = json::array();
  for (const auto& set : design.sets)
    j["spring_sets"].push_back({{"name", set.name}, {"description", set.description}});
  j["frequency_range_hz"] = {s.frequencies_hz.front(), s.frequencies_hz.back()};
  j["measurements"] = measured.size();
  if (!measured.empty()) write_measured_table(folder / "reach_vs_measured.csv", design, measured);
  write_json(folder / "reach.json", j);
}

void write_sampling_report(const fs::path& folder, const SineWave& wave,
                           const EncoderModel& encoder, const SamplingErrors& errors,
                           const Trace& samples) {
  write_json(folder / "sampling.json", sampling_json(wave, encoder, errors));
  write_trace(folder / "trace.csv", samples);
}

void write_fit_report(const fs::path& folder, const Trace& trace, const SineFit& fit) {
  write_json(folder / "fit.json", fit_json(fit));
  CsvWriter csv(folder / "fit.csv", {"time_s", "position_um", "fit_um", "residual_um"});
  for (std::size_t i = 0; i < trace.time_s.size(); ++i) {
    const double model_m = fit.position_m(trace.time_s[i]);
    csv.number(trace.time_s[i])
        .number(trace.position_m[i] / kMicrometre)
        .number(model_m / kMicrometre);
    csv.number((trace.position_m[i] - model_m) / kMicrometre).end_row();
  }
}

void write_batch_report(const fs::path& folder, const std::vector<BatchFit>& fits) {
  json list = json::array();
  {
    CsvWriter csv(folder / "validation_table.csv",
                  {"trace", "f_target_hz", "f_fit_hz", "err_f_pct", "a_target_um", "a_fit_um",
                   "err_a_pct", "f_fit_std_hz", "a_fit_std_um", "residual_rms_um", "samples"});
    for (const auto& row : fits) {
      const auto& f = row.fit;
      const double nan = std::numeric_limits<double>::quiet_NaN();
      const double f_target = row.target_frequency_hz.value_or(nan);
      const double a_target = row.target_amplitude_m.value_or(nan);
      csv.text(row.trace)
          .number(f_target)
          .number(f.frequency_hz)
          .number(error_pct(f.frequency_hz, f_target));
      csv.number(a_target / kMicrometre)
          .number(f.amplitude_m / kMicrometre)
          .number(error_pct(f.amplitude_m, a_target));
      csv.number(f.frequency_std_hz)
          .number(f.amplitude_std_m / kMicrometre)
          .number(f.residual_rms_m / kMicrometre);
      csv.number(static_cast<double>(f.samples)).end_row();
      json j = fit_json(f);
      j["trace"] = row.trace;
      j["f_target_hz"] = optional_number_json(row.target_frequency_hz);
      j["a_target_um"] = optional_number_json(row.target_amplitude_m, kMicrometre);
      list.push_back(j);
    }
  }
  write_json(folder / "fits.json", list);
}

}  // namespace spreadsim::actuator
