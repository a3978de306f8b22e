// spreadsim: DEM simulation and analysis of powder spreading for powder-bed additive manufacturing.
#include <cmath>
#include <cstdlib>
#include <iostream>

#include "commands.hpp"
#include "core/error.hpp"
#include "core/stop_signals.hpp"
#include "spreadsim/build_info.hpp"

namespace {

// The exit statuses, as the README's table lists them.
namespace exit_status {
constexpr int success = 0;
constexpr int bad_input = 1;   // a scenario, file or value that cannot be used
constexpr int usage = 2;       // the command line itself: an unknown flag, a missing argument
constexpr int run_failed = 3;  // a run that started and went unstable, or a study's failed cases
constexpr int internal = 4;    // a defect of spreadsim (please report it)
}  // namespace exit_status

// Every floating-point flag of every command must be finite: CLI11 reads "nan" and "inf" as
// numbers, which then pass range checks such as PositiveNumber.
void require_finite_flags(CLI::App& app) {
  static const CLI::Validator finite(
      [](std::string& text) {
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        return end != text.c_str() && !std::isfinite(value) ? "must be a finite number, got " + text
                                                            : std::string();
      },
      "");
  for (CLI::Option* option : app.get_options())
    if (option->get_type_name().find("FLOAT") != std::string::npos) option->check(finite);
  for (CLI::App* command : app.get_subcommands([](CLI::App*) { return true; }))
    require_finite_flags(*command);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"spreadsim: discrete element simulation of powder spreading"};
  app.set_version_flag("--version", std::string("spreadsim ") + spreadsim::build_info::version +
                                        " (" + spreadsim::build_info::commit() + ")");
  app.require_subcommand(1);
  spreadsim::cli::add_run_command(app);
  spreadsim::cli::add_analyze_command(app);
  spreadsim::cli::add_xray_command(app);
  spreadsim::cli::add_actuator_command(app);
  spreadsim::cli::add_powder_command(app);
  spreadsim::cli::add_kinematics_command(app);
  spreadsim::cli::add_study_command(app);
  spreadsim::cli::add_report_command(app);
  spreadsim::cli::add_bench_command(app);
  spreadsim::cli::add_keys_command(app);
  require_finite_flags(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int status = app.exit(e);  // prints the help, the version or the usage error
    return status == 0 ? exit_status::success : exit_status::usage;
  } catch (const spreadsim::Stopped& e) {
    std::cerr << "spreadsim: " << e.what() << "\n";
    return 128 + e.signal();
  } catch (const spreadsim::RunFailed& e) {
    std::cerr << "spreadsim: error: " << e.what() << "\n";
    return exit_status::run_failed;
  } catch (const spreadsim::Error& e) {
    std::cerr << "spreadsim: error: " << e.what() << "\n";
    return exit_status::bad_input;
  } catch (const std::exception& e) {
    std::cerr << "spreadsim: internal error: " << e.what() << "\n";
    return exit_status::internal;
  }
  return exit_status::success;
}
