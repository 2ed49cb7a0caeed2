#pragma once
// The headless command line: simulate, converge, trace, check (and render, registered by the
// app library when it is built). main() decides headless vs. GUI before any window opens.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "gyropanel/aircraft_profile.hpp"
#include "gyropanel/flight_plan.hpp"

namespace gyropanel::cli {

// Exit statuses, the contract other tools rely on.
inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 1;
inline constexpr int kExitUsage = 2;

// Adds one subcommand to the app. The subcommand's callback stores its exit status in
// exit_status (CLI11 callbacks cannot return one).
struct CommandRegistrar {
  std::string name;
  std::function<void(CLI::App& app, int& exit_status)> add;
};

// True when argv[1] names a headless subcommand (or is --help / --version).
bool is_headless_invocation(int argc, char** argv, const std::vector<CommandRegistrar>& extra);

int run_headless(int argc, char** argv, const std::vector<CommandRegistrar>& extra);

// When argv[1] looks like a mistyped command rather than a flight file (no such file, and no
// '/' or '.' in it), the one-line usage error to print; the GUI is then not started.
std::optional<std::string> unknown_command_message(int argc, char** argv,
                                                   const std::vector<CommandRegistrar>& extra);

struct LoadedInputs {
  FlightPlan plan;
  AircraftProfile profile;
};
// Reads a flight table and an aircraft profile (the default one when aircraft_path is
// empty), printing every diagnostic to stderr as FILE:LINE:COL: error: message.
// Returns nothing when there was an error.
std::optional<LoadedInputs> load_inputs(const std::string& flight_path,
                                        const std::string& aircraft_path);

}  // namespace gyropanel::cli
