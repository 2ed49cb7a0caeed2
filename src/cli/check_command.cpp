// gyropanel check: validates tables; one summary line per valid file, diagnostics for the rest.
#include <cstdio>
#include <memory>

#include "gyropanel/cli/commands.hpp"
#include "gyropanel/model/table_reader.hpp"
#include "gyropanel/cli/output.hpp"

namespace gyropanel::cli {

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
              if (!args->aircraft_path.empty()) {
                const ProfileReadResult p = read_aircraft_profile_file(args->aircraft_path);
                for (const Diagnostic& d : p.diagnostics) std::fprintf(stderr, "%s\n", format_diagnostic(d).c_str());
                if (p.ok)
                  std::printf("%s: ok, aircraft \"%s\", %zu tanks, %.1f kg of fuel\n", args->aircraft_path.c_str(),
                              p.profile.name.c_str(), p.profile.tanks.size(), p.profile.total_initial_fuel_kg());
                all_ok = all_ok && p.ok;
              }
              for (const std::string& file : args->files) {
                const TableReadResult r = read_table_file(file);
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
