#include "process/run_spreading.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>

#include "analysis/layer_quality.hpp"
#include "core/error.hpp"
#include "core/format.hpp"
#include "core/progress.hpp"
#include "core/stop_signals.hpp"
#include "io/checkpoint.hpp"
#include "io/layer_report.hpp"
#include "io/particle_table.hpp"
#include "io/report_files.hpp"
#include "io/run_folder.hpp"
#include "io/thermo_log.hpp"
#include "io/vtk_writer.hpp"
#include "process/actuator_trace.hpp"
#include "process/layer_stack.hpp"
#include "process/posed_bodies.hpp"
#include "process/preparation.hpp"
#include "process/run_scenario.hpp"
#include "process/scenario_sections.hpp"
#include "process/spreading_setup.hpp"
#include "spreadsim/build_info.hpp"

namespace spreadsim::process {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// The set-up is built from the written scenario.toml, for a fresh run as for a restart, so both
// use the very same numbers.
SpreadingSetup setup_from_folder(const fs::path& folder, const std::string& name) {
  SpreadingScenario scenario = scenario_of_work_folder(folder);
  scenario.name = name;
  return build_spreading_setup(scenario);
}

std::string unverified_note(const fs::path& checkpoint) {
  return "note: " + checkpoint.string() +
         " has the first checkpoint format, without checksum or scenario key: restored unverified";
}

// The particles of the layer: centres at most `layer_top` above the substrate.
std::vector<analysis::Sphere> spheres_up_to(const dem::ParticleStore& p, const dem::Domain& domain,
                                            double layer_top) {
  std::vector<analysis::Sphere> spheres;
  spheres.reserve(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.position[i].z <= layer_top)
      spheres.push_back({domain.wrapped(p.position[i]), p.radius[i]});
  return spheres;
}

// The tool's index among the bodies when its transverse oscillation is driven by the actuator.
std::optional<std::size_t> driven_tool(const std::vector<dem::MeshWall>& bodies) {
  for (std::size_t b = 0; b < bodies.size(); ++b)
    if (bodies[b].name == "tool" && bodies[b].driven) return b;
  return std::nullopt;
}

class SpreadingRun {
 public:
  // A preparation stops after the last step before the spread stage: the kinematic acts from
  // the stage's first step on (at its start time, an oscillation already has its full speed).
  SpreadingRun(SpreadingSetup setup, io::RunFolder folder, const SpreadingRunOptions& options,
               bool preparing)
      : setup_(std::move(setup)),
        folder_(std::move(folder)),
        options_(options),
        sim_(setup_.simulation, setup_.particles, {}, setup_.bodies),
        bodies_(sim_.meshes(), setup_.resolved.bed.width_m),
        driven_tool_(driven_tool(sim_.meshes())),
        stop_before_s_(preparing ? std::optional<double>(setup_.stages.lift_end_s) : std::nullopt),
        total_steps_(steps_for(preparing ? setup_.stages.lift_end_s : setup_.stages.end_s(),
                               sim_.time_step())),
        key_{preparing ? preparation_key(setup_.resolved) : scenario_key(setup_.resolved),
             folder_.file("scenario.toml").string()} {
    if (setup_.resolved.output.frames_every_s) {
      frames_.emplace(folder_.path());
      frame_every_ = steps_between_frames(*setup_.resolved.output.frames_every_s, sim_.time_step(),
                                          total_steps_);
    }
    thermo_every_ = io::thermo_every_steps(setup_.resolved.output.thermo_every_s, sim_.time_step(),
                                           total_steps_);
  }

  void start_fresh() {
    start_thermo();
    start_actuator_trace(std::nullopt);
    write_frame();
    log("fill: " + std::to_string(sim_.particles().size()) +
        " particles on the reservoir grid, reservoir depth " +
        format_number(setup_.reservoir_depth_m * 1e3) + " mm");
  }

  // Starts from a prepared state: its frames and wall time stay with the preparation.
  void start_from(const fs::path& preparation) {
    const io::StateKey key{preparation_key(setup_.resolved),
                           (preparation / preparation_file).string()};
    const io::RunProgress saved = io::read_checkpoint(io::checkpoint_in(preparation), sim_, key);
    if (!saved.verified) log(unverified_note(io::checkpoint_in(preparation)));
    preparation_ = PreparationUsed{fs::absolute(preparation), saved.wall_time_s};
    start_thermo();
    start_actuator_trace(std::nullopt);
    write_frame();
    log("from the preparation " + preparation_->folder.string() + " at t = " +
        format_number(sim_.time()) + " s (step " + std::to_string(sim_.counters().steps) + ")");
  }

  void restore() {
    const io::RunProgress saved = io::read_checkpoint(checkpoint_file(), sim_, key_);
    if (!saved.verified) log(unverified_note(checkpoint_file()));
    wall_before_ = saved.wall_time_s;
    thermo_.emplace(io::ThermoLog::resume(folder_.file(thermo_file), sim_.meshes(), sim_.time()));
    start_actuator_trace(sim_.time());
    if (frames_) {
      std::vector<std::string> names;
      for (const auto& body : sim_.meshes()) names.push_back(body.name);
      frames_->resume(saved.frame_times, names);
    }
    log("restart from the checkpoint at t = " + format_number(sim_.time()) + " s (step " +
        std::to_string(sim_.counters().steps) + ")");
  }

  void write_frame() {
    if (frames_)
      frames_->write(sim_.particles(), sim_.contact_counts(), sim_.time(), bodies_.at(sim_.time()));
  }

  // Steps to the end or to the pause time; true when the end was reached.
  bool advance() {
    const std::int64_t first = sim_.counters().steps;
    Progress progress(setup_.resolved.name, total_steps_, options_.progress, 2.0, first);
    const auto session_start = Clock::now();
    auto last_checkpoint = session_start;
    const double checkpoint_every = 60.0 * setup_.resolved.output.checkpoint_every_min;
    std::string stage = stage_at(setup_.stages, sim_.time());
    record_finished_layers();
    for (std::int64_t s = first; s < total_steps_;) {
      const std::int64_t steps = steps_in_one_call(s + 1, stage);
      if (steps == 0) break;  // the stop time
      particle_steps_ += sim_.run(steps);
      s += steps;  // the step just taken, whose duties follow
      if (actuator_) actuator_->record(sim_);
      if (frames_ && s % frame_every_ == 0) write_frame();
      if (const std::string now = stage_at(setup_.stages, sim_.time()); now != stage) {
        log(now + " begins at t = " + format_number(sim_.time()) + " s");
        stage = now;
        record_finished_layers();
      }
      if (s % thermo_every_ == 0 || s == total_steps_) thermo_->write(sim_, stage);
      if (s % guard_every_steps == 0 || s == total_steps_) {
        guard();
        if (std::chrono::duration<double>(Clock::now() - last_checkpoint).count() >=
            checkpoint_every) {
          checkpoint(session_start);
          last_checkpoint = Clock::now();
        }
      }
      if (options_.pause_at_s && sim_.time() >= *options_.pause_at_s) {
        guard();
        checkpoint(session_start);
        log("paused at t = " + format_number(sim_.time()) + " s; continue with --restart " +
            folder_.path().string());
        return false;
      }
      if (const int signal = StopSignals::requested()) stop_for(signal, session_start);
      progress.update(s, stage + ", t = " + format_number(sim_.time()) + " s, " +
                             std::to_string(sim_.particles().size()) + " particles");
    }
    progress.finish();
    wall_session_ = std::chrono::duration<double>(Clock::now() - session_start).count();
    return true;
  }

  // How many steps from step `s` (the next to take) on can go in one call: up to the first step
  // with a duty after it (the actuator's record, a frame, a stage's start, thermo, a guard, the
  // pause, the run's end), short of the stop time. Within one call the second half kick of a step
  // rides in the next step's drift pass (dem/velocity_verlet.hpp): the same bits, a pass fewer.
  // The times are those the steps will reach, summed as the world sums them.
  std::int64_t steps_in_one_call(std::int64_t s, const std::string& stage) const {
    const double dt = sim_.time_step();
    double t = sim_.time();
    std::int64_t steps = 0;
    for (std::int64_t step = s; step <= total_steps_; ++step) {
      if (stop_before_s_ && t + dt >= *stop_before_s_) break;
      t += dt;
      ++steps;
      const bool duty =
          actuator_ || (frames_ && step % frame_every_ == 0) || step % thermo_every_ == 0 ||
          step % guard_every_steps == 0 || step == total_steps_ ||
          (options_.pause_at_s && t >= *options_.pause_at_s) || stage_at(setup_.stages, t) != stage;
      if (duty) break;
    }
    return steps;
  }

  // Keeps the state after the last step of the preparation: the folder becomes a preparation.
  nlohmann::json finish_preparation() {
    guard();
    checkpoint(wall_before_ + wall_session_);
    if (frames_) frames_->finish();
    log("prepared at t = " + format_number(sim_.time()) + " s (step " +
        std::to_string(sim_.counters().steps) + "), the last step before the spread stage");
    folder_.commit();
    return {{"time_s", sim_.time()},
            {"steps", sim_.counters().steps},
            {"wall_time_s", wall_before_ + wall_session_},
            {"particles", sim_.particles().size()}};
  }

  nlohmann::json finish() {
    if (frames_) frames_->finish();
    io::write_particle_csv(folder_.file(setup_.resolved.output.final_state_csv), sim_.particles());
    const auto layer = layer_spheres();
    const auto quality = analysis::analyse_layer(layer, setup_.analysis);
    nlohmann::json metrics = state_metrics(sim_);
    const nlohmann::json layer_numbers = io::layer_metrics(quality, setup_.analysis);
    for (const auto& [key, value] : layer_numbers.items()) metrics[key] = value;
    metrics["particles_above_layer"] = sim_.particles().size() - layer.size();
    add_layer_stack(metrics, layer, quality);
    add_process_metrics(metrics);
    add_actuator_metrics(metrics);
    io::write_layer_report(folder_.path(), quality, setup_.analysis,
                           {{"particles", sim_.particles().size()}});
    io::write_json_file(folder_.file("metrics.json"), metrics);
    std::error_code ec;
    fs::remove(checkpoint_file(), ec);
    folder_.commit();
    return metrics;
  }

  const fs::path& work_folder() const { return folder_.path(); }

 private:
  static constexpr const char* thermo_file = "thermo.csv";
  static constexpr const char* actuator_file = "actuator.csv";

  fs::path checkpoint_file() const { return io::checkpoint_in(folder_.path()); }

  // The particles of the layer (or the stack) as they are now.
  std::vector<analysis::Sphere> layer_spheres() const {
    return spheres_up_to(sim_.particles(), setup_.simulation.domain,
                         *setup_.resolved.analysis.layer_top_m);
  }
  std::size_t layer_count() const { return setup_.plate_levels_m.size(); }
  fs::path layer_file(std::size_t k) const {
    return folder_.file("layer_" + std::to_string(k + 1) + ".json");
  }

  // A multi-layer run judges each layer but the last when its relax ends (the last with the run's
  // own analysis): the stack's numbers go into layer_<k>.json, which a restart finds there.
  void record_finished_layers() {
    const std::vector<LayerStages> layers = every_layer(setup_.stages);
    for (std::size_t k = 0; k + 1 < layers.size(); ++k) {
      if (sim_.time() < layers[k].relax_end_s || fs::exists(layer_file(k))) continue;
      analysis::LayerAnalysisSettings settings = setup_.analysis;
      settings.window.substrate_z = setup_.plate_levels_m[k];
      const auto spheres = layer_spheres();
      const auto quality = analysis::analyse_layer(spheres, settings);
      const nlohmann::json row =
          stack_row(static_cast<int>(k + 1), sim_.time(), spheres, quality, settings);
      io::write_json_file(layer_file(k), row);
      log("layer " + std::to_string(k + 1) + " of " + std::to_string(layers.size()) +
          ": packing fraction " + format_number(row["packing_fraction_mean"].get<double>()) +
          " over the stack, " + format_number(row["solid_um"].get<double>()) + " um of solid");
    }
  }

  // layers.csv and metrics["layers"]: every layer's row, the last from the run's own analysis.
  void add_layer_stack(nlohmann::json& m, const std::vector<analysis::Sphere>& spheres,
                       const analysis::LayerQuality& quality) const {
    if (layer_count() < 2) return;
    std::vector<nlohmann::json> rows;
    for (std::size_t k = 0; k + 1 < layer_count(); ++k)
      rows.push_back(nlohmann::json::parse(std::ifstream(layer_file(k))));
    rows.push_back(
        stack_row(static_cast<int>(layer_count()), sim_.time(), spheres, quality, setup_.analysis));
    rows = with_deposits(std::move(rows), setup_.resolved.bed.gap_m,
                         *setup_.resolved.stages.layer_thickness_m);
    write_layers_csv(folder_.file("layers.csv"), rows);
    m["layers"] = rows;
  }

  // Only a spreading run has one: a preparation ends before the oscillation starts.
  void start_actuator_trace(std::optional<double> resume_time_s) {
    if (!driven_tool_ || stop_before_s_) return;
    actuator_.emplace(*setup_.actuator, *driven_tool_, folder_.file(actuator_file), sim_,
                      resume_time_s);
  }

  // Over the tool's pass over the analysis window, the part of the spread that lays the layer.
  void add_actuator_metrics(nlohmann::json& m) const {
    if (!actuator_) return;
    const TimeWindow pass = analysis_window_pass(setup_.resolved, setup_.stages);
    m["actuator_spring_set"] = setup_.resolved.kinematics.actuator->spring_set;
    const nlohmann::json achieved = actuator_->report(pass.from_s, pass.to_s);
    for (const auto& [key, value] : achieved.items()) m[key] = value;
  }

  void start_thermo() {
    thermo_.emplace(io::ThermoLog::start(folder_.file(thermo_file), sim_.meshes()));
    thermo_->write(sim_, stage_at(setup_.stages, sim_.time()));
  }

  void log(const std::string& line) {
    if (options_.progress)
      *options_.progress << setup_.resolved.name << ": " << line << "\n" << std::flush;
    std::ofstream(folder_.file("log.txt"), std::ios::app) << line << "\n";
  }

  // A stop asked for by a signal: the state goes into the checkpoint, the work folder stays.
  [[noreturn]] void stop_for(int signal, Clock::time_point session_start) {
    guard();
    checkpoint(session_start);
    const std::string line = "stopped by signal " + std::to_string(signal) +
                             " at t = " + format_number(sim_.time()) +
                             " s; continue with spreadsim run --restart " + folder_.path().string();
    log(line);
    throw Stopped(signal, line);
  }

  void guard() {
    if (sim_.particles().size() == 0)
      throw RunFailed("every particle has left the bed and the reservoir by t = " +
                      format_number(sim_.time()) + " s (" + stage_at(setup_.stages, sim_.time()) +
                      "; they are removed there): nothing is left to spread or analyse");
    guard_driven_tool();
    const auto bad = sim_.find_instability(setup_.resolved.numerics.max_particle_speed_m_s);
    if (!bad) return;
    const fs::path last = checkpoint_file();
    throw RunFailed("the run went unstable at t = " + format_number(sim_.time()) + " s (" +
                    stage_at(setup_.stages, sim_.time()) + "): particle " +
                    std::to_string(bad->particle_id) + " at (" + format_number(bad->position.x) +
                    ", " + format_number(bad->position.y) + ", " + format_number(bad->position.z) +
                    ") m moves at " + format_number(bad->speed_m_s) +
                    " m/s (limit simulation.max_particle_speed_m_s = " +
                    format_number(setup_.resolved.numerics.max_particle_speed_m_s) + "); " +
                    (fs::exists(last) ? "the last good checkpoint is " + last.string()
                                      : "no checkpoint was written yet") +
                    "; a smaller simulation.time_step_s usually cures it");
  }

  // The bodies reach beyond the periodic width by the width (the largest transverse amplitude the
  // set-up allows); a driven roller that swings further has gone astray.
  void guard_driven_tool() const {
    if (!driven_tool_) return;
    const double y = sim_.driven_states()[*driven_tool_].displacement_m;
    const double width = setup_.resolved.bed.width_m;
    if (std::isfinite(y) && std::abs(y) <= width) return;
    throw RunFailed(
        "the actuator-driven roller swung " + format_number(y * 1e3) + " mm across at t = " +
        format_number(sim_.time()) + " s, beyond geometry.width_mm (" + format_number(width * 1e3) +
        " mm): check [kinematics.actuator] and its design (moving mass, springs, damping)");
  }

  void checkpoint(Clock::time_point session_start) {
    checkpoint(wall_before_ + std::chrono::duration<double>(Clock::now() - session_start).count());
  }
  void checkpoint(double wall_time_s) {
    io::write_checkpoint(checkpoint_file(), sim_,
                         {frames_ ? frames_->times() : std::vector<double>{}, wall_time_s}, key_);
  }

  void add_process_metrics(nlohmann::json& m) const {
    const auto& sc = setup_.resolved;
    const double wall = wall_before_ + wall_session_;
    const auto& st = setup_.stages;
    m["wall_time_s"] = wall;
    m["threads"] = omp_get_max_threads();
    m["particle_steps_per_s"] =
        wall_session_ > 0 ? static_cast<double>(particle_steps_) / wall_session_ : 0.0;
    m["particles_initial"] = sc.powder.particles;
    m["particles_removed"] = sim_.counters().particles_removed;
    m["kinematics"] = to_string(sc.kinematics.type);
    m["stage_end_times_s"] = {{"settle", st.settle_end_s()},
                              {"lift", st.lift_end_s},
                              {"spread", st.spread_end_s},
                              {"relax", st.relax_end_s}};
    m["reservoir_depth_mm"] = setup_.reservoir_depth_m * 1e3;
    m["powder_supply_ratio"] =
        setup_.powder_solid_volume_m3 / (sc.bed.bed_length_m * sc.bed.width_m * sc.bed.gap_m * 0.5);
    m["frames"] = frames_ ? frames_->count() : 0;
    if (preparation_) {
      m["preparation"] = preparation_->folder.string();
      m["preparation_wall_time_s"] = preparation_->wall_time_s;
    }
    m["spreadsim_version"] = build_info::version;
    m["spreadsim_commit"] = build_info::commit();
    m["scenario"] = to_json(scenario_table(sc));
  }

  SpreadingSetup setup_;
  io::RunFolder folder_;
  const SpreadingRunOptions& options_;
  dem::Simulation sim_;
  PosedBodies bodies_;
  std::optional<std::size_t> driven_tool_;  // the tool's body index when the actuator drives it
  std::optional<double> stop_before_s_;
  std::int64_t total_steps_;
  io::StateKey key_;  // of the scenario values this run's state depends on
  struct PreparationUsed {
    fs::path folder;
    double wall_time_s;
  };
  std::optional<PreparationUsed> preparation_;
  std::optional<io::FrameSeries> frames_;
  std::int64_t frame_every_ = 0;
  std::optional<io::ThermoLog> thermo_;
  std::int64_t thermo_every_ = 1;
  std::optional<ActuatorTrace> actuator_;
  double wall_before_ = 0.0, wall_session_ = 0.0;
  std::int64_t particle_steps_ = 0;
};

}  // namespace

SpreadingScenario scenario_of_work_folder(const fs::path& partial_folder) {
  if (!fs::is_regular_file(partial_folder / "scenario.toml"))
    throw Error(partial_folder.string() +
                ": no unfinished run to continue (no scenario.toml there)");
  ConfigDocument document = ConfigDocument::from_file(partial_folder / "scenario.toml");
  return read_spreading_scenario(document);
}

SpreadingOutcome run_spreading(const SpreadingScenario& scenario,
                               const SpreadingRunOptions& options) {
  if (options.from_preparation && (options.restart || options.preparation_only))
    throw Error("a run from a preparation neither continues a checkpoint nor prepares");
  std::optional<SpreadingScenario> resolved;
  if (!options.restart) resolved = resolve_spreading_scenario(scenario);
  if (options.from_preparation) check_preparation_fits(*options.from_preparation, *resolved);
  const StopSignals stop_signals;  // Ctrl-C and SIGTERM end the run with a checkpoint
  io::RunFolder folder = io::RunFolder::resumable(options.out_dir, options.restart);
  const std::string name =
      options.restart ? fs::path(options.out_dir).filename().string() : scenario.name;
  if (resolved) write_resolved_scenario(folder.file("scenario.toml"), scenario_table(*resolved));
  if (resolved && options.preparation_only)
    write_preparation_table(folder.file(preparation_file), *resolved);
  // A restart goes on as what it was started as.
  const bool preparing = fs::is_regular_file(folder.file(preparation_file));
  SpreadingSetup setup = [&] {
    try {
      return setup_from_folder(folder.path(), name);
    } catch (...) {
      if (!options.restart) folder.discard();  // a fresh run that could not start leaves nothing
      throw;
    }
  }();
  SpreadingRun run(std::move(setup), std::move(folder), options, preparing);
  if (options.restart)
    run.restore();
  else if (options.from_preparation)
    run.start_from(*options.from_preparation);
  else
    run.start_fresh();
  if (!run.advance()) return {false, false, run.work_folder(), {}};
  const fs::path destination = fs::absolute(options.out_dir);
  if (preparing) return {true, true, destination, run.finish_preparation()};
  return {true, false, destination, run.finish()};
}

}  // namespace spreadsim::process
