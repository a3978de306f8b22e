#pragma once
// The pieces the xray sub-commands share: the options of how transmission becomes effective depth
// (--energy-kev / --calibration / --spectrum / --tube-kv and the beam's details, resolved by
// process::resolve_conversion) and their registration.
#include <CLI/CLI.hpp>

#include "process/xray_conversion.hpp"

namespace spreadsim::cli {

void add_conversion_options(CLI::App* command, process::XrayConversionRequest& arguments);

void add_xray_analyze_command(CLI::App& xray);
void add_xray_simulate_command(CLI::App& xray);
void add_xray_analyze_set_command(CLI::App& xray);

}  // namespace spreadsim::cli
