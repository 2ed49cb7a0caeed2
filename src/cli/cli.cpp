#include "gyropanel/cli/cli.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "gyropanel/cli/commands.hpp"
#include "gyropanel/cli/output.hpp"
#include "gyropanel/model/edit_distance.hpp"
#include "gyropanel/model/table_reader.hpp"

namespace gyropanel::cli {
namespace {

std::vector<CommandRegistrar> all_commands(const Frontends& frontends) {
  std::vector<CommandRegistrar> commands{simulate_command(), converge_command(), trace_command(),  export_command(),
                                         check_command(),    import_command(),   lesson_command(), fly_command()};
  if (frontends.render) commands.push_back(render_command(frontends.render));
  return commands;
}

// True when argv[1] names a headless subcommand (or is --help / --version).
bool is_headless_invocation(int argc, char** argv, const std::vector<CommandRegistrar>& commands) {
  if (argc < 2) return false;
  const std::string first = argv[1];
  if (first == "--help" || first == "-h" || first == "--version") return true;
  for (const CommandRegistrar& c : commands)
    if (first == c.name) return true;
  return false;
}

// When argv[1] looks like a mistyped command rather than a flight file (no such file, and no
// '/' or '.' in it), the one-line usage error to print; the window is then not opened.
std::optional<std::string> unknown_command_message(int argc, char** argv,
                                                   const std::vector<CommandRegistrar>& commands) {
  if (argc < 2) return std::nullopt;
  const std::string word = argv[1];
  std::error_code ec;
  if (word.empty() || word[0] == '-' || word.find_first_of("/.") != std::string::npos ||
      std::filesystem::exists(word, ec))
    return std::nullopt;
  // Suggest the command with the smallest edit distance, if it is close.
  std::string names, best;
  std::size_t best_distance = 3;
  for (const CommandRegistrar& c : commands) {
    names += (names.empty() ? "" : ", ") + c.name;
    if (const std::size_t d = edit_distance(word, c.name); d < best_distance) {
      best_distance = d;
      best = c.name;
    }
  }
  std::string message = "gyropanel: unknown command \"" + word + "\"";
  if (!best.empty()) message += "; did you mean \"" + best + "\"?";
  return message + " (commands: " + names + "; or give a flight file to open the cockpit)";
}

}  // namespace

int run_command_line(int argc, char** argv, const Frontends& frontends) {
  const std::vector<CommandRegistrar> commands = all_commands(frontends);
  if (is_headless_invocation(argc, argv, commands)) return run_headless(argc, argv, commands);
  if (const auto message = unknown_command_message(argc, argv, commands)) {
    std::fprintf(stderr, "%s\n", message->c_str());
    return kExitUsage;
  }
  if (!frontends.cockpit) {
    std::string names;
    for (const CommandRegistrar& c : commands) names += (names.empty() ? "" : ", ") + c.name;
    std::fprintf(stderr,
                 "gyropanel: this build has no cockpit (built with GYROPANEL_BUILD_APP=OFF); "
                 "use a headless command: %s (see --help)\n",
                 names.c_str());
    return kExitUsage;
  }
  CockpitParse parsed = parse_cockpit_command_line(argc, argv);
  if (parsed.exit_status) return *parsed.exit_status;
  return frontends.cockpit(parsed.request);
}

std::optional<AircraftProfile> load_aircraft(const std::string& aircraft, const FlightSettings* settings,
                                             const std::string& flight_path) {
  std::string folder;
  std::string name = aircraft;  // the option wins over the table's setting
  if (name.empty() && settings && !settings->aircraft.empty()) {
    name = settings->aircraft;
    folder = std::filesystem::path(flight_path).parent_path().string();
  }
  if (name.empty()) return default_aircraft_profile();
  AircraftLookup found = find_aircraft_profile(name, folder);
  print_diagnostics(found.read.diagnostics);
  if (!found.read.ok) return std::nullopt;
  return std::move(found.read.profile);
}

std::optional<LoadedInputs> load_inputs(const std::string& flight_path, const std::string& aircraft_path) {
  TableReadResult table = read_table_file(flight_path);
  print_diagnostics(table.diagnostics);
  std::optional<AircraftProfile> profile;
  if (table.plan || !aircraft_path.empty())
    profile = load_aircraft(aircraft_path, table.plan ? &table.plan->settings : nullptr, flight_path);
  if (!table.plan || !profile) return std::nullopt;
  return LoadedInputs{std::move(*table.plan), std::move(*profile)};
}

}  // namespace gyropanel::cli
