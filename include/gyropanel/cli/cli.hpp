#pragma once
// The command line: simulate, converge, trace, check, render, or the cockpit window. main()
// calls run_command_line, which decides headless or window before any window opens.
#include <optional>
#include <string>

#include "gyropanel/cli/requests.hpp"
#include "gyropanel/model/aircraft_profile.hpp"
#include "gyropanel/model/flight_plan.hpp"

namespace gyropanel::cli {

// The whole program's command line. A subcommand (or --help, --version) runs headless; a
// mistyped command is a usage error; anything else opens the cockpit through frontends.
int run_command_line(int argc, char** argv, const Frontends& frontends);

struct LoadedInputs {
  FlightPlan plan;
  AircraftProfile profile;
};
// The aircraft of a flight: `aircraft` (--aircraft NAME|FILE) when given, else the table's
// `#! aircraft` setting (a file relative to the table at flight_path), else the trainer; the
// diagnostics printed to stderr, nothing when the profile does not read.
std::optional<AircraftProfile> load_aircraft(const std::string& aircraft, const FlightSettings* settings,
                                             const std::string& flight_path);
// Reads a flight table and its aircraft profile (load_aircraft), printing every diagnostic to
// stderr as FILE:LINE:COL: error: message. Returns nothing when there was an error.
std::optional<LoadedInputs> load_inputs(const std::string& flight_path, const std::string& aircraft_path);

}  // namespace gyropanel::cli
