#include "process/roller_load.hpp"

#include <cmath>

#include "actuator/frequency_sweep.hpp"
#include "actuator/sine_fit.hpp"
#include "core/csv_table.hpp"
#include "core/error.hpp"
#include "core/format.hpp"
#include "process/run_spreading.hpp"
#include "process/spreading_setup.hpp"

namespace spreadsim::process {
namespace {

namespace fs = std::filesystem;

// The load on the whole roller over the window: actuator.csv's own, or thermo.csv's scaled.
actuator::Trace load_series(const fs::path& run, double scale, const TimeWindow& w,
                            fs::path& source) {
  const bool driven = fs::is_regular_file(run / "actuator.csv");
  source = run / (driven ? "actuator.csv" : "thermo.csv");
  const CsvTable table(source);
  const std::vector<double> time = table.numbers("time_s");
  const std::vector<double> load = table.numbers(driven ? "powder_load_n" : "tool_fy_n");
  actuator::Trace trace;
  for (std::size_t r = 0; r < time.size(); ++r)
    if (time[r] >= w.from_s && time[r] <= w.to_s) {
      trace.time_s.push_back(time[r]);
      trace.position_m.push_back(driven ? load[r] : scale * load[r]);
    }
  return trace;
}

}  // namespace

RollerLoad roller_load(const fs::path& run, const RollerLoadOptions& o) {
  if (!fs::is_regular_file(run / "scenario.toml"))
    throw Error(run.string() + ": not a run folder (no scenario.toml there)");
  const SpreadingScenario sc = scenario_of_work_folder(run);
  const KinematicSpec& k = sc.kinematics;
  if (k.type != Kinematic::transverse_oscillation)
    throw Error(run.string() + ": the run's roller does not oscillate transversely (kinematics " +
                to_string(k.type) + ")");
  RollerLoad r;
  r.frequency_hz = k.frequency_hz;
  r.target_amplitude_m = k.amplitude_m;
  const double length = o.roller_length_m > 0.0
                            ? o.roller_length_m
                            : (k.actuator ? k.actuator->roller_length_m : 80e-3);
  r.load_scale = length / sc.bed.width_m;
  const TimeWindow w = analysis_window_pass(sc, stage_times(sc));
  r.from_s = w.from_s;
  r.to_s = w.to_s;
  const actuator::Trace load = load_series(run, r.load_scale, w, r.source);
  r.samples = load.time_s.size();
  const double interval =
      r.samples > 1 ? (load.time_s.back() - load.time_s.front()) / double(r.samples - 1) : 0.0;
  if (r.samples < 8 || interval > 0.25 / r.frequency_hz)
    throw Error(r.source.string() + ": " + std::to_string(r.samples) +
                " samples of the load over the tool's pass over the window (" +
                format_number(w.from_s) + " to " + format_number(w.to_s) + " s), " +
                format_number(interval * 1e3) + " ms apart: too few to resolve " +
                format_number(r.frequency_hz) + " Hz; run it again with output.thermo_every_s = " +
                format_number(0.25 / r.frequency_hz) + " or less");
  double squares = 0.0;
  for (const double f : load.position_m) squares += f * f;
  r.rms_n = std::sqrt(squares / static_cast<double>(r.samples));
  r.harmonic_n = actuator::fit_sine_at(load, r.frequency_hz).amplitude_m;
  const actuator::ActuatorDesign design = actuator::read_actuator_design(
      o.spring_sets_file.empty()
          ? (k.actuator ? k.actuator->spring_sets_file : actuator::default_spring_sets_file())
          : o.spring_sets_file);
  const std::string wanted = !o.spring_set.empty() ? o.spring_set
                             : k.actuator          ? k.actuator->spring_set
                                                   : "";
  const actuator::SpringSet* set =
      wanted.empty() ? &actuator::least_force_set(design, r.target_amplitude_m, r.frequency_hz)
                     : actuator::find_spring_set(design, wanted);
  if (!set) throw Error("spring set '" + wanted + "' is not one of " + design.source);
  r.spring_set = set->name;
  r.dynamic_stiffness_n_m =
      actuator::force_amplitude_n(actuator::oscillator_of(design, *set), r.frequency_hz, 1.0);
  r.amplitude_change_m = r.harmonic_n / r.dynamic_stiffness_n_m;
  return r;
}

}  // namespace spreadsim::process
