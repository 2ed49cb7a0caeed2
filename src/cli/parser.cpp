// The one file that includes CLI11: CommandBuilder and OptionRef over CLI::App, the headless
// run, and the cockpit's command line.
#include <cstdio>
#include <filesystem>

#include <CLI/CLI.hpp>

#include "gyropanel/cli/commands.hpp"
#include "gyropanel/model/aircraft_profile.hpp"

namespace gyropanel::cli {

OptionRef& OptionRef::required() {
  option_->required();
  return *this;
}
OptionRef& OptionRef::show_default() {
  option_->capture_default_str();
  return *this;
}
OptionRef& OptionRef::one_of(const std::vector<std::string>& names) {
  option_->check(CLI::IsMember(names));
  return *this;
}
OptionRef& OptionRef::aircraft_name_or_file() {
  option_->check(CLI::Validator(
      [](const std::string& value) {
        std::error_code ec;
        if (bundled_aircraft_profile(value) || !looks_like_aircraft_name(value) || std::filesystem::exists(value, ec))
          return std::string();  // a path that is no file is the reader's error (exit 1)
        return unknown_aircraft_message(value);
      },
      "NAME|FILE"));
  return *this;
}
OptionRef& OptionRef::in_range(int lo, int hi) {
  option_->check(CLI::Range(lo, hi));
  return *this;
}
OptionRef& OptionRef::in_range(unsigned lo, unsigned hi) {
  option_->check(CLI::Range(lo, hi));
  return *this;
}
OptionRef& OptionRef::positive() {
  option_->check(CLI::PositiveNumber);
  return *this;
}
OptionRef& OptionRef::excludes(const OptionRef& other) {
  option_->excludes(other.option_);
  return *this;
}

OptionRef CommandBuilder::option(const std::string& name, std::string& into, const std::string& help) {
  return OptionRef(app_->add_option(name, into, help));
}
OptionRef CommandBuilder::option(const std::string& name, std::vector<std::string>& into, const std::string& help) {
  return OptionRef(app_->add_option(name, into, help));
}
OptionRef CommandBuilder::option(const std::string& name, int& into, const std::string& help) {
  return OptionRef(app_->add_option(name, into, help));
}
OptionRef CommandBuilder::option(const std::string& name, unsigned& into, const std::string& help) {
  return OptionRef(app_->add_option(name, into, help));
}
OptionRef CommandBuilder::option(const std::string& name, double& into, const std::string& help) {
  return OptionRef(app_->add_option(name, into, help));
}
OptionRef CommandBuilder::option(const std::string& name, std::optional<double>& into, const std::string& help) {
  return OptionRef(app_->add_option(name, into, help));
}
OptionRef CommandBuilder::flag(const std::string& name, bool& into, const std::string& help) {
  return OptionRef(app_->add_flag(name, into, help));
}
void CommandBuilder::on_run(std::function<int()> run) {
  app_->callback([run = std::move(run), status = exit_status_] { *status = run(); });
}

int run_headless(int argc, char** argv, const std::vector<CommandRegistrar>& commands) {
  CLI::App app{
      "gyropanel: replays a flight from a maneuver table on aircraft instruments.\n"
      "Without a command it opens the cockpit window: gyropanel [FLIGHT.csv] [--aircraft NAME|FILE]",
      "gyropanel"};
  app.set_version_flag("--version", std::string("gyropanel ") + GYROPANEL_VERSION);
  app.require_subcommand(1);
  int exit_status = kExitOk;
  // Every command is listed, but only the one asked for gets its options: defining all of
  // them cost most of the program's own start-up.
  const std::string asked = argc >= 2 ? argv[1] : "";
  for (const CommandRegistrar& c : commands) {
    CLI::App* sub = app.add_subcommand(c.name, c.description);
    if (c.name != asked) continue;
    CommandBuilder command(sub, &exit_status);
    c.define(command);
  }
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

CockpitParse parse_cockpit_command_line(int argc, char** argv) {
  CLI::App cli_app{"gyropanel: the cockpit window. gyropanel [FLIGHT.csv] [--aircraft NAME|FILE]", "gyropanel"};
  CockpitParse parsed;
  int unused_status = kExitOk;
  CommandBuilder command(&cli_app, &unused_status);
  SimulationFlags sim;
  EnvironmentFlags environment;
  command.option(
      "FLIGHT", parsed.request.flight,
      "Maneuver table (CSV), or a recorded track (.gpx, .igc, .kml, .acmi) to import; default: the built-in flight 1");
  sim.add_to(command);
  environment.add_to(command);
  command.option("--units", parsed.request.units, "aviation or si (default: as last time)").one_of({"aviation", "si"});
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
  std::string error;
  const std::optional<SettingsOverride> settings = environment.override_given(error);
  if (!settings) {
    std::fprintf(stderr, "gyropanel: %s\nRun 'gyropanel --help' for usage.\n", error.c_str());
    parsed.exit_status = kExitUsage;
    return parsed;
  }
  parsed.request.settings = *settings;
  parsed.request.instruments = environment.mode();
  return parsed;
}

}  // namespace gyropanel::cli
