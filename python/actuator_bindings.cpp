// spreadsim.actuator: the oscillating roller's actuator as `spreadsim actuator` models it: force
// per spring set, reachable amplitude, controller sampling and sine fits of encoder traces.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "actuator/actuator_report.hpp"
#include "actuator/batch_fit.hpp"
#include "actuator/frequency_sweep.hpp"
#include "actuator/sampling.hpp"
#include "bindings.hpp"
#include "conversions.hpp"
#include "core/error.hpp"

namespace spreadsim::python {
namespace {

namespace py = pybind11;
using namespace spreadsim::actuator;

constexpr double kMicrometre = 1e-6;

std::filesystem::path spring_sets_file(const std::optional<std::filesystem::path>& given) {
  return given ? *given : default_spring_sets_file();
}

std::vector<double> grid_of(const std::vector<double>& frequency_hz, double step_hz) {
  if (frequency_hz.size() != 2) throw Error("frequency_hz: give (min, max) [Hz]");
  return frequency_grid(frequency_hz[0], frequency_hz[1], step_hz);
}

py::list set_names(const ActuatorDesign& design) {
  py::list names;
  for (const auto& set : design.sets) names.append(set.name);
  return names;
}

// [set][frequency] as a (sets, frequencies) array, each value times `scale`.
py::array_t<double> per_set_array(const std::vector<std::vector<double>>& rows, double scale) {
  const std::size_t columns = rows.empty() ? 0 : rows.front().size();
  py::array_t<double> array({rows.size(), columns});
  auto view = array.mutable_unchecked<2>();
  for (std::size_t s = 0; s < rows.size(); ++s)
    for (std::size_t f = 0; f < columns; ++f) view(s, f) = scale * rows[s][f];
  return array;
}

py::array_t<std::int64_t> indices_of(const std::vector<std::size_t>& values) {
  py::array_t<std::int64_t> array(values.size());
  for (std::size_t i = 0; i < values.size(); ++i)
    array.mutable_at(i) = static_cast<std::int64_t>(values[i]);
  return array;
}

py::dict force(const std::optional<std::filesystem::path>& spring_sets, double amplitude_um,
               const std::vector<double>& frequency_hz, double step_hz) {
  if (!(amplitude_um > 0.0)) throw Error("amplitude_um: must be positive");
  const ActuatorDesign design = read_actuator_design(spring_sets_file(spring_sets));
  const ForceSweep sweep =
      sweep_force(design, amplitude_um * kMicrometre, grid_of(frequency_hz, step_hz));
  py::dict result = to_python(force_json(design, sweep));
  result["sets"] = set_names(design);
  result["frequency_hz"] = array_of(sweep.frequencies_hz);
  result["force_n"] = per_set_array(sweep.force_n, 1.0);
  result["best_set"] = indices_of(sweep.best_set);
  return result;
}

py::dict curves(const ReachCurves& c) {
  return py::dict(py::arg("reach_um") = per_set_array(c.reach_m, 1.0 / kMicrometre),
                  py::arg("best_um") = array_of(c.best_m, 1.0 / kMicrometre),
                  py::arg("best_set") = indices_of(c.best_set));
}

py::list compared_rows(const ActuatorDesign& design, const std::vector<ReachAtMeasurement>& rows) {
  py::list list;
  for (const auto& r : rows)
    list.append(
        py::dict(py::arg("f_target_hz") = r.measured.target_frequency_hz,
                 py::arg("f_real_hz") = r.measured.measured_frequency_hz,
                 py::arg("a_target_um") = r.measured.target_amplitude_m / kMicrometre,
                 py::arg("a_real_um") = r.measured.measured_amplitude_m / kMicrometre,
                 py::arg("reach_continuous_um") = r.reach_continuous_m / kMicrometre,
                 py::arg("reach_intermittent_um") = r.reach_intermittent_m / kMicrometre,
                 py::arg("best_continuous_set") = design.sets[r.best_continuous_set].name,
                 py::arg("best_intermittent_set") = design.sets[r.best_intermittent_set].name));
  return list;
}

py::dict reach(const std::optional<std::filesystem::path>& spring_sets,
               const std::vector<double>& frequency_hz, double step_hz,
               const py::object& measured) {
  const ActuatorDesign design = read_actuator_design(spring_sets_file(spring_sets));
  const ReachSweep sweep = sweep_reach(design, grid_of(frequency_hz, step_hz));
  std::vector<ReachAtMeasurement> compared;
  if (!measured.is_none()) {
    const std::filesystem::path file =
        py::isinstance<py::str>(measured) && measured.cast<std::string>() == "default"
            ? default_measured_motion_file()
            : measured.cast<std::filesystem::path>();
    compared = reach_at_measurements(design, read_measured_motion(file));
  }
  py::dict result = to_python(design_json(design));
  result["sets"] = set_names(design);
  result["frequency_hz"] = array_of(sweep.frequencies_hz);
  result["continuous"] = curves(sweep.continuous);
  result["intermittent"] = curves(sweep.intermittent);
  result["measured"] = compared_rows(design, compared);
  return result;
}

py::dict sample(double frequency_hz, double rate_sa_s, double amplitude_um, double resolution_um,
                double noise_um, unsigned seed, double phase_deg,
                std::optional<double> duration_s) {
  const SineWave wave{frequency_hz, amplitude_um * kMicrometre,
                      phase_deg * std::numbers::pi / 180.0, 0.0};
  const EncoderModel encoder{rate_sa_s, resolution_um * kMicrometre, noise_um * kMicrometre, seed};
  const SamplingErrors errors =
      sampling_errors(frequency_hz, rate_sa_s, wave.amplitude_m, encoder.resolution_m);
  if (duration_s && !(*duration_s > 0.0)) throw Error("duration_s: must be positive");
  const Trace trace = sample_sine(wave, encoder, duration_s.value_or(2.0 / frequency_hz));
  py::dict result = to_python(sampling_json(wave, encoder, errors));
  result["time_s"] = array_of(trace.time_s);
  result["position_um"] = array_of(trace.position_m, 1.0 / kMicrometre);
  return result;
}

// A trace file, or its samples: time_s and position_um of one length.
py::dict fit(const py::object& trace, const py::object& position_um) {
  if (position_um.is_none())
    return to_python(fit_json(fit_trace_file(trace.cast<std::filesystem::path>())));
  std::vector<double> position_m = numbers_of(position_um, "position_um");
  for (double& p : position_m) p *= kMicrometre;
  return to_python(fit_json(
      fit_sine(trace_of(numbers_of(trace, "time_s"), std::move(position_m), "the trace arrays"))));
}

py::list fit_batch(const std::filesystem::path& folder) {
  py::list rows;
  for (const auto& r : fit_folder(folder)) {
    py::dict row = to_python(fit_json(r.fit));
    row["trace"] = r.trace;
    row["f_target_hz"] = r.target_frequency_hz ? py::cast(*r.target_frequency_hz) : py::none();
    row["a_target_um"] =
        r.target_amplitude_m ? py::cast(*r.target_amplitude_m / kMicrometre) : py::none();
    rows.append(row);
  }
  return rows;
}

}  // namespace

void bind_actuator(py::module_& actuator) {
  actuator.def("force", &force, py::arg("spring_sets") = py::none(), py::arg("amplitude_um") = 50.0,
               py::arg("frequency_hz") = std::vector<double>{50.0, 1500.0},
               py::arg("step_hz") = 1.0,
               "The voice-coil force to oscillate the roller at `amplitude_um` over the "
               "frequencies, per spring set (`spring_sets`: a TOML file, default "
               "scenarios/actuator/spring_sets.toml), as `spreadsim actuator force` gives it: "
               "spring_sets.json's numbers (natural frequency, least force, bands within the "
               "continuous and intermittent limits per set, bands covered, best-set runs) and "
               "'sets' (names), 'frequency_hz' (n,), 'force_n' (sets, n), 'best_set' (n,) "
               "(indices into 'sets').");
  actuator.def("reach", &reach, py::arg("spring_sets") = py::none(),
               py::arg("frequency_hz") = std::vector<double>{50.0, 1500.0},
               py::arg("step_hz") = 1.0, py::arg("measured") = "default",
               "The largest amplitude within the voice coil's limits per frequency and set, as "
               "`spreadsim actuator reach` gives it: the design ('moving_mass_g', the force "
               "limits), 'sets', 'frequency_hz' (n,), 'continuous' and 'intermittent': "
               "{reach_um (sets, n), best_um (n,), best_set (n,)}, and 'measured': the model's "
               "reach at each measured frequency of `measured` (a CSV with f_target_hz, "
               "f_real_hz, a_target_um, a_real_um; 'default': the study's camera validation; "
               "None: none).");
  actuator.def("sample", &sample, py::arg("frequency_hz") = 1000.0, py::arg("rate_sa_s") = 8000.0,
               py::arg("amplitude_um") = 25.0, py::arg("resolution_um") = 1.25,
               py::arg("noise_um") = 0.0, py::arg("seed") = 1u, py::arg("phase_deg") = 0.0,
               py::arg("duration_s") = py::none(),
               "A sine as the controller samples it (rate, encoder resolution, noise), as "
               "`spreadsim actuator sample` gives it: sampling.json's numbers (samples per "
               "period, worst hold and interpolation errors, lag, quantisation) and the samples "
               "'time_s', 'position_um' (two periods unless `duration_s`).");
  actuator.def("fit", &fit, py::arg("trace"), py::arg("position_um") = py::none(),
               "The four-parameter sine fit of an encoder trace, as `spreadsim actuator fit` "
               "makes it: `trace` a CSV (columns time_s, position_um), or the times [s] with "
               "`position_um` beside them. Returns fit.json's numbers: frequency_hz, "
               "amplitude_um, phase_rad, offset_um with their standard errors (_std), "
               "residual_rms_um, surface_speed_mm_s, samples.");
  actuator.def("fit_batch", &fit_batch, py::arg("folder"),
               "Every trace (*.csv) of a folder fitted, as `spreadsim actuator fit --batch`: a "
               "list of fit dicts with 'trace' and the targets of targets.csv (f_target_hz, "
               "a_target_um; None where it lists none).");
}

}  // namespace spreadsim::python
