#include "cli.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "commands.hpp"
#include "gyropanel/table_reader.hpp"

namespace gyropanel::cli {
namespace {

std::vector<CommandRegistrar> all_commands(const std::vector<CommandRegistrar>& extra) {
  std::vector<CommandRegistrar> commands{simulate_command(), converge_command(), trace_command(),
                                         check_command()};
  commands.insert(commands.end(), extra.begin(), extra.end());
  return commands;
}

void print_diagnostics(const std::vector<Diagnostic>& diagnostics) {
  for (const Diagnostic& d : diagnostics) std::fprintf(stderr, "%s\n", format_diagnostic(d).c_str());
}

}  // namespace

bool is_headless_invocation(int argc, char** argv, const std::vector<CommandRegistrar>& extra) {
  if (argc < 2) return false;
  const std::string first = argv[1];
  if (first == "--help" || first == "-h" || first == "--version") return true;
  for (const CommandRegistrar& c : all_commands(extra))
    if (first == c.name) return true;
  return false;
}

std::optional<std::string> unknown_command_message(int argc, char** argv,
                                                   const std::vector<CommandRegistrar>& extra) {
  if (argc < 2) return std::nullopt;
  const std::string word = argv[1];
  std::error_code ec;
  if (word.empty() || word[0] == '-' || word.find_first_of("/.") != std::string::npos ||
      std::filesystem::exists(word, ec))
    return std::nullopt;
  // Suggest the command with the smallest edit distance, if it is close.
  auto distance = [](const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
      std::size_t diagonal = row[0];
      row[0] = i;
      for (std::size_t j = 1; j <= b.size(); ++j) {
        const std::size_t above = row[j];
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
        diagonal = above;
      }
    }
    return row[b.size()];
  };
  std::string names, best;
  std::size_t best_distance = 3;
  for (const CommandRegistrar& c : all_commands(extra)) {
    names += (names.empty() ? "" : ", ") + c.name;
    if (const std::size_t d = distance(word, c.name); d < best_distance) {
      best_distance = d;
      best = c.name;
    }
  }
  std::string message = "gyropanel: unknown command \"" + word + "\"";
  if (!best.empty()) message += "; did you mean \"" + best + "\"?";
  return message + " (commands: " + names + "; or give a flight file to open the cockpit)";
}

int run_headless(int argc, char** argv, const std::vector<CommandRegistrar>& extra) {
  CLI::App app{"gyropanel: replays a flight from a maneuver table on aircraft instruments.\n"
               "Without a command it opens the cockpit window: gyropanel [FLIGHT.csv] [--aircraft FILE]",
               "gyropanel"};
  app.set_version_flag("--version", std::string("gyropanel ") + "0.1.0");
  app.require_subcommand(1);
  int exit_status = kExitOk;
  for (const CommandRegistrar& c : all_commands(extra)) c.add(app, exit_status);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // Every other parse problem is a usage error: one clear line, exit status 2.
    std::fprintf(stderr, "gyropanel: %s\nRun 'gyropanel %s--help' for usage.\n", e.what(),
                 argc >= 2 && std::string(argv[1]).rfind("-", 0) != 0 ? (std::string(argv[1]) + " ").c_str() : "");
    return kExitUsage;
  }
  return exit_status;
}

std::optional<LoadedInputs> load_inputs(const std::string& flight_path, const std::string& aircraft_path) {
  TableReadResult table = read_table_file(flight_path);
  print_diagnostics(table.diagnostics);
  std::optional<AircraftProfile> profile;
  if (aircraft_path.empty()) {
    profile = default_aircraft_profile();
  } else {
    ProfileReadResult read = read_aircraft_profile_file(aircraft_path);
    print_diagnostics(read.diagnostics);
    if (read.ok) profile = std::move(read.profile);
  }
  if (!table.plan || !profile) return std::nullopt;
  return LoadedInputs{std::move(*table.plan), std::move(*profile)};
}

}  // namespace gyropanel::cli
