#include "process/actuator_trace.hpp"

#include <cmath>
#include <sstream>

#include "actuator/sine_fit.hpp"
#include "core/csv_table.hpp"

namespace spreadsim::process {
namespace {

constexpr double um = 1e-6;
constexpr const char* header = "time_s,position_um,target_um,drive_force_n,powder_load_n";

io::SeriesFile series_of(const std::filesystem::path& file, std::optional<double> resume_time_s) {
  return resume_time_s ? io::SeriesFile::resume(file, header, *resume_time_s)
                       : io::SeriesFile::start(file, header);
}

}  // namespace

ActuatorTrace::ActuatorTrace(ActuatorDrive drive, std::size_t body,
                             const std::filesystem::path& file, const dem::Simulation& simulation,
                             std::optional<double> resume_time_s)
    : drive_(std::move(drive)),
      body_(body),
      file_(file),
      series_(series_of(file, resume_time_s)),
      samples_(simulation.driven_states()[body].samples) {}

void ActuatorTrace::record(const dem::Simulation& sim) {
  const dem::DrivenAxisState& s = sim.driven_states()[body_];
  if (s.samples == samples_) return;
  samples_ = s.samples;
  const double t = sim.time();
  const double load = drive_.load_scale * sim.mesh_loads()[body_].force.y;
  std::ostringstream row;
  row << io::series_cell(t) << ',' << io::series_cell(s.displacement_m / um) << ','
      << io::series_cell(drive_.drive.target_m(t) / um) << ',' << io::series_cell(s.drive_force_n)
      << ',' << io::series_cell(load);
  series_.append(row.str());
}

nlohmann::json ActuatorTrace::report(double from_s, double to_s) const {
  const actuator::FeedforwardDrive& d = drive_.drive;
  nlohmann::json m{
      {"actuator_target_amplitude_um", d.target.amplitude_m / um},
      {"actuator_commanded_amplitude_um", d.commanded_amplitude_m() / um},
      {"actuator_free_amplitude_um", actuator::free_amplitude_m(d, drive_.sample_period_s) / um},
      {"actuator_drive_force_amplitude_n", d.force_amplitude_n()},
      {"actuator_fit_window_s", {from_s, to_s}}};
  const CsvTable table(file_);
  actuator::Trace window;
  double load_squares = 0.0;
  const std::vector<double> time = table.numbers("time_s"), position = table.numbers("position_um"),
                            load = table.numbers("powder_load_n");
  for (std::size_t r = 0; r < time.size(); ++r) {
    if (time[r] < from_s || time[r] > to_s) continue;
    window.time_s.push_back(time[r]);
    window.position_m.push_back(position[r] * um);
    load_squares += load[r] * load[r];
  }
  const double periods = (to_s - from_s) * d.target.frequency_hz;
  if (window.time_s.size() < 8 || periods < 2.0) return m;
  const actuator::SineFit fit = actuator::fit_sine(window);
  m["actuator_amplitude_um"] = fit.amplitude_m / um;
  m["actuator_amplitude_std_um"] = fit.amplitude_std_m / um;
  m["actuator_frequency_hz"] = fit.frequency_hz;
  m["actuator_offset_um"] = fit.offset_m / um;
  m["actuator_powder_load_rms_n"] =
      std::sqrt(load_squares / static_cast<double>(window.time_s.size()));
  return m;
}

}  // namespace spreadsim::process
