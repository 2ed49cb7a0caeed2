#pragma once
// The subcommands and the options they share, over CLI11. Only src/cli includes this: no
// other layer sees CLI11.
#include <functional>
#include <string>

#include <CLI/CLI.hpp>

#include "gyropanel/cli/cli.hpp"
#include "gyropanel/cli/exit_codes.hpp"
#include "gyropanel/cli/requests.hpp"
#include "gyropanel/model/kinematics.hpp"

namespace gyropanel::cli {

// Adds one subcommand to the app. The subcommand's callback stores its exit status in
// exit_status (CLI11 callbacks cannot return one).
struct CommandRegistrar {
  std::string name;
  std::function<void(CLI::App& app, int& exit_status)> add;
};

CommandRegistrar simulate_command();
CommandRegistrar converge_command();
CommandRegistrar trace_command();
CommandRegistrar check_command();
// `render`: parses into a RenderRequest and hands it to the renderer.
CommandRegistrar render_command(std::function<int(const RenderRequest&)> render);

// --aircraft, --steps and --integrator, the same on every command that simulates.
struct SimulationFlags {
  std::string aircraft_path;
  int steps_per_maneuver = SimOptions{}.steps_per_maneuver;
  std::string integrator = "euler";

  void add_to(CLI::App& command, bool with_steps = true);
  SimOptions options() const;  // call after parsing; names are validated by CLI11
};

// `gyropanel [FLIGHT.csv] ...`: the cockpit's own options. Returns the request, or the exit
// status when parsing ended the program (--help, a usage error).
struct CockpitParse {
  CockpitRequest request;
  std::optional<int> exit_status;
};
CockpitParse parse_cockpit_command_line(int argc, char** argv);

}  // namespace gyropanel::cli
