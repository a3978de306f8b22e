// spreadsim: DEM simulation and analysis of powder spreading for powder-bed additive manufacturing.
#include <iostream>

#include "commands.hpp"
#include "core/error.hpp"
#include "core/stop_signals.hpp"
#include "spreadsim/build_info.hpp"

int main(int argc, char** argv) {
  CLI::App app{"spreadsim: discrete element simulation of powder spreading"};
  app.set_version_flag("--version", std::string("spreadsim ") + spreadsim::build_info::version + " (" +
                                        spreadsim::build_info::commit() + ")");
  app.require_subcommand(1);
  spreadsim::cli::add_run_command(app);
  spreadsim::cli::add_analyze_command(app);
  spreadsim::cli::add_xray_command(app);
  spreadsim::cli::add_actuator_command(app);
  spreadsim::cli::add_powder_command(app);
  spreadsim::cli::add_kinematics_command(app);
  spreadsim::cli::add_study_command(app);
  spreadsim::cli::add_bench_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const spreadsim::Stopped& e) {
    std::cerr << "spreadsim: " << e.what() << "\n";
    return 128 + e.signal();
  } catch (const spreadsim::Error& e) {
    std::cerr << "spreadsim: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "spreadsim: internal error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
