// gyropanel check: validates tables; one summary line per valid file, diagnostics for the rest.
#include <cstdio>
#include <memory>

#include "gyropanel/cli/cli.hpp"
#include "gyropanel/cli/commands.hpp"
#include "gyropanel/cli/engine_run.hpp"
#include "gyropanel/cli/output.hpp"
#include "gyropanel/model/table_reader.hpp"

namespace gyropanel::cli {
namespace {

// A warning when the real engine model runs the tanks dry during the flight.
std::optional<Diagnostic> fuel_warning(const std::string& file, const FlightPlan& plan,
                                       const AircraftProfile& profile) {
  if (!profile.has_engine) return std::nullopt;  // a glider: no fuel to run out of
  const EngineRun run = run_engine(plan, profile, SimOptions{}, plan.settings.environment);
  if (!run.ran) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "the fuel is not checked: the flight lasts more than the %.0f hours the real "
                  "engine model is run for",
                  kMaxRealInstrumentsFlightS / 3600.0);
    return Diagnostic{file, 0, 0, Severity::Warning, buf};
  }
  if (!run.exhausted_at_s) return std::nullopt;
  const int m = run.exhausted_in_maneuver;
  const int line = m >= 0 && std::size_t(m) < plan.maneuvers.size() ? plan.maneuvers[std::size_t(m)].source_line : 0;
  char buf[300];
  std::snprintf(buf, sizeof buf,
                "the fuel is exhausted at %s (%.1f s), in maneuver %d: the engine stops there (%.1f kg of fuel, "
                "aircraft \"%s\", --instruments real)",
                clock_text(*run.exhausted_at_s).c_str(), *run.exhausted_at_s, m, profile.total_initial_fuel_kg(),
                profile.name.c_str());
  return Diagnostic{file, line, 0, Severity::Warning, buf};
}

// "ok, aircraft "...", 3 tanks, 150.0 kg of fuel" or "ok, aircraft "...", no engine".
void print_profile_ok(const std::string& given, const AircraftProfile& p) {
  if (p.has_engine)
    std::printf("%s: ok, aircraft \"%s\", %zu tanks, %.1f kg of fuel\n", given.c_str(), p.name.c_str(), p.tanks.size(),
                p.total_initial_fuel_kg());
  else
    std::printf("%s: ok, aircraft \"%s\", no engine\n", given.c_str(), p.name.c_str());
}

// The profile a table flies with: --aircraft's, else the table's own setting, else the trainer.
std::optional<AircraftProfile> table_profile(const std::optional<AircraftProfile>& given, const std::string& file,
                                             const FlightPlan& plan) {
  if (given) return given;
  return load_aircraft("", &plan.settings, file);
}

}  // namespace

CommandRegistrar check_command() {
  struct Args {
    std::vector<std::string> files;
    std::string aircraft_path;
  };
  return {"check", "Validate maneuver tables (and an aircraft profile)", [](CommandBuilder& cmd) {
            auto args = std::make_shared<Args>();
            cmd.option("FLIGHT", args->files, "Maneuver tables (CSV)").required();
            cmd.option("--aircraft", args->aircraft_path,
                       "Also validate this aircraft (trainer, glider, fast-trainer or a profile file) and "
                       "check the tables with it; default: each table's '#! aircraft' setting, else trainer")
                .aircraft_name_or_file();
            cmd.on_run([args]() -> int {
              bool all_ok = true;
              std::optional<AircraftProfile> given;
              if (!args->aircraft_path.empty()) {
                given = load_aircraft(args->aircraft_path, nullptr, "");
                if (given) print_profile_ok(args->aircraft_path, *given);
                all_ok = given.has_value();
              }
              for (const std::string& file : args->files) {
                TableReadResult r = read_table_file(file);
                // A bad --aircraft is reported above; the tables are then checked with the trainer.
                const std::optional<AircraftProfile> profile = !r.plan ? std::nullopt
                                                               : args->aircraft_path.empty()
                                                                   ? table_profile(given, file, *r.plan)
                                                                   : given.value_or(default_aircraft_profile());
                if (r.plan && profile)
                  if (std::optional<Diagnostic> w = fuel_warning(file, *r.plan, *profile)) r.diagnostics.push_back(*w);
                for (const Diagnostic& d : r.diagnostics) std::fprintf(stderr, "%s\n", format_diagnostic(d).c_str());
                if (!r.plan || !profile) {  // a table whose own aircraft does not read is not ok either
                  all_ok = false;
                  continue;
                }
                const FlightPlan& plan = *r.plan;
                int warnings = 0;
                for (const Diagnostic& d : r.diagnostics) warnings += d.severity == Severity::Warning;
                std::printf("%s: ok, %d maneuvers, %.1f s (%s)%s%s%s\n", file.c_str(), plan.maneuver_count(),
                            plan.total_duration_s(), clock_text(plan.total_duration_s()).c_str(),
                            plan.has_roll ? ", roll given" : "", plan.has_pitch ? ", pitch given" : "",
                            warnings ? (", " + std::to_string(warnings) + " warning(s)").c_str() : "");
              }
              return all_ok ? kExitOk : kExitBadInput;
            });
          }};
}

}  // namespace gyropanel::cli
