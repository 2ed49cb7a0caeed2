// gyropanel [FLIGHT.csv]: the cockpit window's own options, parsed here so that no other layer
// needs CLI11; the window gets a CockpitRequest.
#include <cstdio>

#include "gyropanel/cli/commands.hpp"

namespace gyropanel::cli {

CockpitParse parse_cockpit_command_line(int argc, char** argv) {
  CLI::App cli_app{"gyropanel: the cockpit window. gyropanel [FLIGHT.csv] [--aircraft FILE]", "gyropanel"};
  CockpitParse parsed;
  SimulationFlags sim;
  cli_app.add_option("FLIGHT", parsed.request.flight, "Maneuver table (CSV); default: the built-in flight 1");
  sim.add_to(cli_app);
  cli_app.add_option("--units", parsed.request.units, "aviation or si (default: as last time)")
      ->check(CLI::IsMember({"aviation", "si"}));
  try {
    cli_app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    parsed.exit_status = cli_app.exit(e);
    return parsed;
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "gyropanel: %s\nRun 'gyropanel --help' for usage.\n", e.what());
    parsed.exit_status = kExitUsage;
    return parsed;
  }
  parsed.request.aircraft_path = sim.aircraft_path;
  parsed.request.sim = sim.options();
  return parsed;
}

}  // namespace gyropanel::cli
