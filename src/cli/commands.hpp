#pragma once
// The built-in headless commands and the options they share.
#include <string>

#include "cli.hpp"
#include "gyropanel/kinematics.hpp"

namespace gyropanel::cli {

CommandRegistrar simulate_command();
CommandRegistrar converge_command();
CommandRegistrar trace_command();
CommandRegistrar check_command();

// --aircraft, --steps and --integrator, the same on every command that simulates.
struct SimulationFlags {
  std::string aircraft_path;
  int steps_per_maneuver = SimOptions{}.steps_per_maneuver;
  std::string integrator = "euler";

  void add_to(CLI::App& command, bool with_steps = true);
  SimOptions options() const;  // call after parsing; names are validated by CLI11
};

}  // namespace gyropanel::cli
