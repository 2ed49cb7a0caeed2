#pragma once
// The subcommands and the options they share. Commands define their options through
// CommandBuilder, a thin layer over CLI11 that src/cli/parser.cpp implements: CLI11's headers
// (slow to compile) reach that one file only.
#include <functional>
#include <string>
#include <vector>

#include "gyropanel/cli/cli.hpp"
#include "gyropanel/cli/exit_codes.hpp"
#include "gyropanel/cli/requests.hpp"
#include "gyropanel/model/flight_settings.hpp"
#include "gyropanel/model/kinematics.hpp"
#include "gyropanel/model/real_environment.hpp"
#include "gyropanel/model/real_instruments.hpp"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace gyropanel::cli {

// One option being defined: its checks, in CLI11's words (the help and errors are CLI11's).
class OptionRef {
 public:
  explicit OptionRef(CLI::Option* option) : option_(option) {}
  OptionRef& required();
  OptionRef& show_default();  // "[10000]" in the help
  OptionRef& one_of(const std::vector<std::string>& names);
  OptionRef& in_range(int lo, int hi);
  OptionRef& aircraft_name_or_file();  // a bundled profile's name or an existing file
  OptionRef& in_range(unsigned lo, unsigned hi);
  OptionRef& positive();
  OptionRef& excludes(const OptionRef& other);

 private:
  CLI::Option* option_;
};

// A command (or the cockpit's own command line) being defined.
class CommandBuilder {
 public:
  // exit_status receives what the run function returns.
  CommandBuilder(CLI::App* app, int* exit_status) : app_(app), exit_status_(exit_status) {}
  OptionRef option(const std::string& name, std::string& into, const std::string& help);
  OptionRef option(const std::string& name, std::vector<std::string>& into, const std::string& help);
  OptionRef option(const std::string& name, int& into, const std::string& help);
  OptionRef option(const std::string& name, unsigned& into, const std::string& help);
  OptionRef option(const std::string& name, double& into, const std::string& help);
  OptionRef option(const std::string& name, std::optional<double>& into, const std::string& help);
  OptionRef flag(const std::string& name, bool& into, const std::string& help);
  // What runs once the command line has been parsed; returns the exit status.
  void on_run(std::function<int()> run);

 private:
  CLI::App* app_;
  int* exit_status_;
};

// One subcommand: its name, its one-line description, and how it defines its options. The
// run function handed to on_run sets the program's exit status.
struct CommandRegistrar {
  std::string name;
  std::string description;
  std::function<void(CommandBuilder& command)> define;
};

CommandRegistrar simulate_command();
CommandRegistrar converge_command();
CommandRegistrar trace_command();
CommandRegistrar export_command();
CommandRegistrar check_command();
CommandRegistrar import_command();
CommandRegistrar lesson_command();
CommandRegistrar fly_command();
// `render`: parses into a RenderRequest and hands it to the renderer.
CommandRegistrar render_command(std::function<int(const RenderRequest&)> render);

// Runs one of the commands on argv (argv[1] names it, or is --help / --version).
int run_headless(int argc, char** argv, const std::vector<CommandRegistrar>& commands);

// --aircraft, --steps and --integrator, the same on every command that simulates.
struct SimulationFlags {
  std::string aircraft_path;
  int steps_per_maneuver = SimOptions{}.steps_per_maneuver;
  std::string integrator = "euler";

  void add_to(CommandBuilder& command, bool with_steps = true);
  SimOptions options() const;  // call after parsing; names are validated by CLI11
};

// The flight's environment and the instrument model, the same on every command that reads
// instruments (docs/instruments.md).
struct EnvironmentFlags {
  std::string instruments = "real";
  std::string origin;  // LAT,LON,ELEV_M
  std::optional<double> qnh_hpa;
  std::optional<double> isa_dev_c;
  std::optional<double> kollsman;
  std::optional<double> variation;
  std::optional<double> dip;
  std::vector<std::string> failures;  // NAME@SECONDS
  std::vector<std::string> wind;      // FROM_DEG@KT[@ALT_FT]
  std::string turbulence;             // "" = not given
  std::optional<double> turbulence_seed;

  void add_to(CommandBuilder& command);
  // The table file's settings with every option given on the command line put over them
  // (--fail adds to the file's failures), or nothing with a one-line reason (a usage
  // error).
  std::optional<FlightSettings> settings_for(const FlightSettings& from_file, std::string& error) const;
  // The options given, as an override to put over any flight's settings (the window and
  // render apply it to each table they load); nothing with a reason when one is malformed.
  std::optional<SettingsOverride> override_given(std::string& error) const;
  InstrumentMode mode() const;
};

// `gyropanel [FLIGHT.csv] ...`: the cockpit's own options. Returns the request, or the exit
// status when parsing ended the program (--help, a usage error).
struct CockpitParse {
  CockpitRequest request;
  std::optional<int> exit_status;
};
CockpitParse parse_cockpit_command_line(int argc, char** argv);

}  // namespace gyropanel::cli
