// gyropanel check: validates tables; one summary line per valid file, diagnostics for the rest.
#include <cstdio>
#include <memory>

#include "gyropanel/cli/commands.hpp"
#include "gyropanel/cli/engine_run.hpp"
#include "gyropanel/cli/output.hpp"
#include "gyropanel/model/table_reader.hpp"

namespace gyropanel::cli {
namespace {

// A warning when the real engine model runs the tanks dry during the flight.
std::optional<Diagnostic> fuel_warning(const std::string& file, const FlightPlan& plan,
                                       const AircraftProfile& profile) {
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

}  // namespace

CommandRegistrar check_command() {
  struct Args {
    std::vector<std::string> files;
    std::string aircraft_path;
  };
  return {"check", "Validate maneuver tables (and an aircraft profile)", [](CommandBuilder& cmd) {
            auto args = std::make_shared<Args>();
            cmd.option("FLIGHT", args->files, "Maneuver tables (CSV)").required();
            cmd.option("--aircraft", args->aircraft_path, "Also validate this aircraft profile (TOML)");
            cmd.on_run([args]() -> int {
              bool all_ok = true;
              AircraftProfile profile = default_aircraft_profile();
              if (!args->aircraft_path.empty()) {
                const ProfileReadResult p = read_aircraft_profile_file(args->aircraft_path);
                if (p.ok) profile = p.profile;
                for (const Diagnostic& d : p.diagnostics) std::fprintf(stderr, "%s\n", format_diagnostic(d).c_str());
                if (p.ok)
                  std::printf("%s: ok, aircraft \"%s\", %zu tanks, %.1f kg of fuel\n", args->aircraft_path.c_str(),
                              p.profile.name.c_str(), p.profile.tanks.size(), p.profile.total_initial_fuel_kg());
                all_ok = all_ok && p.ok;
              }
              for (const std::string& file : args->files) {
                TableReadResult r = read_table_file(file);
                if (r.plan)
                  if (std::optional<Diagnostic> w = fuel_warning(file, *r.plan, profile)) r.diagnostics.push_back(*w);
                for (const Diagnostic& d : r.diagnostics) std::fprintf(stderr, "%s\n", format_diagnostic(d).c_str());
                if (!r.plan) {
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
