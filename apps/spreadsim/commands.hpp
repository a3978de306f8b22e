#pragma once
// Each sub-command registers its options and a callback that does the work.
#include <CLI/CLI.hpp>

namespace spreadsim::cli {

void add_run_command(CLI::App& app);
void add_bench_command(CLI::App& app);
void add_keys_command(CLI::App& app);
void add_analyze_command(CLI::App& app);
void add_xray_command(CLI::App& app);
void add_actuator_command(CLI::App& app);
void add_actuator_load(CLI::App* actuator);  // its `load` subcommand
void add_powder_command(CLI::App& app);
void add_kinematics_command(CLI::App& app);
void add_study_command(CLI::App& app);
void add_report_command(CLI::App& app);
// Applies --threads; 0: OMP_NUM_THREADS where set, else the cores idle now (core/idle_cores.hpp).
void use_threads(int threads);

}  // namespace spreadsim::cli
