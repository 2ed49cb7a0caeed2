// gyropanel simulate: the seed's Table 2 line for one flight.
#include <cstdio>
#include <memory>

#include "gyropanel/cli/commands.hpp"
#include "gyropanel/cli/engine_run.hpp"
#include "gyropanel/cli/lesson_inputs.hpp"
#include "gyropanel/cli/output.hpp"
#include "gyropanel/model/magnetic_field.hpp"
#include "gyropanel/model/trajectory.hpp"

namespace gyropanel::cli {
namespace {

struct SimulateArgs {
  std::string flight;
  SimulationFlags sim;
  EnvironmentFlags environment;
  bool json = false;
};

struct Run {
  const LoadedInputs& in;
  SimOptions options;
  FlightSummary summary;
  std::optional<EngineRun> engine;  // the real engine model's run; none with --instruments ideal
  double variation_deg = 0.0;       // the magnetic field at the start (real_environment.hpp)
  double dip_deg = 0.0;
};

std::string engine_text(const EngineRun& e) {
  char buf[200];
  if (!e.ran)
    std::snprintf(buf, sizeof buf, "not run: the flight is longer than the %.0f hours the real instruments are run for",
                  kMaxRealInstrumentsFlightS / 3600.0);
  else if (e.exhausted_at_s)
    std::snprintf(buf, sizeof buf, "fuel exhausted at %s (%.1f s) in maneuver %d; the engine stopped",
                  clock_text(*e.exhausted_at_s).c_str(), *e.exhausted_at_s, e.exhausted_in_maneuver);
  else
    std::snprintf(buf, sizeof buf, "fuel used %.3f kg, %.3f kg left", e.fuel_used_kg, e.fuel_left_kg);
  return buf;
}

// How the grid's figures were found: Euler in closed form at any n_p (the air path's: in wind
// it steps), the others by stepping.
const char* method(const Run& t) {
  const bool closed = t.summary.integrator == Integrator::Euler && t.in.plan.settings.environment.wind.empty();
  return closed ? "summed in closed form" : "stepped through";
}

void print_simulation_text(const std::string& flight, const Run& t) {
  const FlightSummary& s = t.summary;
  const Extents& e = s.extents;
  std::printf("%s: %s, n_p = %d (%lld steps), duration %.1f s (%s)\n", flight.c_str(), integrator_name(s.integrator),
              t.options.steps_per_maneuver, s.steps, s.duration_s, clock_text(s.duration_s).c_str());
  std::printf("final position   x %12.3f m   y %12.3f m   z %12.3f m\n", s.final_position.x, s.final_position.y,
              s.final_position.z);
  std::printf("path length      %12.3f m\n", s.path_length_m);
  std::printf("extents          x [%.3f, %.3f] m   y [%.3f, %.3f] m   z [%.3f, %.3f] m\n", e.x_min_m, e.x_max_m,
              e.y_min_m, e.y_max_m, e.z_min_m, e.z_max_m);
  std::printf("max altitude     %12.3f m\n", e.z_max_m);
  if (t.in.profile.has_engine)
    std::printf("fuel used        %12.3f kg of %.1f kg\n", s.fuel_used_kg, t.in.profile.total_initial_fuel_kg());
  else
    std::printf("engine           none (no fuel, RPM 0)\n");
  std::printf("(all figures are those of the %lld-step grid, %s)\n", s.steps, method(t));
  if (t.engine && t.in.profile.has_engine) {
    std::printf("real engine      %s\n", engine_text(*t.engine).c_str());
    if (t.engine->ran && t.engine->steps_per_maneuver != t.options.steps_per_maneuver)
      std::printf("(the engine model ran on a grid of n_p = %d)\n", t.engine->steps_per_maneuver);
  }
}

void print_simulation_json(const std::string& flight, const Run& t) {
  const FlightSummary& s = t.summary;
  const Extents& e = s.extents;
  std::string out = "{";
  out += "\"file\": " + json_string(flight);
  out += ", \"integrator\": " + json_string(integrator_name(s.integrator));
  out += ", \"steps\": " + std::to_string(t.options.steps_per_maneuver);
  out += ", \"total_steps\": " + std::to_string(s.steps);
  out += ", \"maneuvers\": " + std::to_string(t.in.plan.maneuver_count());
  out += ", \"duration_s\": " + json_number(s.duration_s);
  out += ", \"final\": {\"x_m\": " + json_number(s.final_position.x) + ", \"y_m\": " + json_number(s.final_position.y) +
         ", \"z_m\": " + json_number(s.final_position.z) + "}";
  out += ", \"path_length_m\": " + json_number(s.path_length_m);
  out += ", \"extents\": {\"x_min_m\": " + json_number(e.x_min_m) + ", \"x_max_m\": " + json_number(e.x_max_m) +
         ", \"y_min_m\": " + json_number(e.y_min_m) + ", \"y_max_m\": " + json_number(e.y_max_m) +
         ", \"z_min_m\": " + json_number(e.z_min_m) + ", \"z_max_m\": " + json_number(e.z_max_m) + "}";
  out += ", \"max_altitude_m\": " + json_number(e.z_max_m);
  if (t.in.profile.has_engine) out += ", \"fuel_used_kg\": " + json_number(s.fuel_used_kg);
  out += ", \"grid_figures\": " + json_string(method(t));
  out += ", \"aircraft\": " + json_string(t.in.profile.name);
  out += ", \"variation_deg\": " + json_number(t.variation_deg) + ", \"dip_deg\": " + json_number(t.dip_deg);
  if (!t.in.profile.has_engine) {
    out += ", \"engine\": \"none\"";  // and no fuel_used_kg, no real_engine
  } else if (t.engine && !t.engine->ran) {
    out += ", \"real_engine\": null";
  } else if (t.engine) {
    const EngineRun& g = *t.engine;
    out += ", \"real_engine\": {\"fuel_used_kg\": " + json_number(g.fuel_used_kg) +
           ", \"fuel_left_kg\": " + json_number(g.fuel_left_kg) +
           ", \"fuel_exhausted_s\": " + (g.exhausted_at_s ? json_number(*g.exhausted_at_s) : std::string("null")) +
           ", \"steps\": " + std::to_string(g.steps_per_maneuver) + "}";
  }
  out += "}";
  std::printf("%s\n", out.c_str());
}

}  // namespace

CommandRegistrar simulate_command() {
  return {"simulate",
          "Integrate a flight and print the seed's Table 2 line "
          "(final x, y, z, path length, extents, fuel)",
          [](CommandBuilder& cmd) {
            auto args = std::make_shared<SimulateArgs>();
            cmd.option("FLIGHT", args->flight, "Maneuver table (CSV), or a lesson (TOML) to fly its flight").required();
            args->sim.add_to(cmd);
            args->environment.add_to(cmd);
            cmd.flag("--json", args->json, "Print one JSON object");
            cmd.on_run([args]() -> int {
              std::optional<FlightInputs> read = load_flight_or_lesson(args->flight, args->sim.aircraft_path);
              if (!read) {
                return kExitBadInput;
              }
              LoadedInputs* inputs = &read->inputs;
              std::string error;
              const std::optional<FlightSettings> settings =
                  args->environment.settings_for(inputs->plan.settings, error);
              if (!settings) {
                std::fprintf(stderr, "gyropanel simulate: %s\n", error.c_str());
                return kExitUsage;
              }
              inputs->plan.settings.environment.wind = settings->environment.wind;
              const SimOptions options = args->sim.options();
              Run run{*inputs, options, summarize_flight(inputs->plan, inputs->profile, options), std::nullopt};
              // The field on the table's start date, as the real instruments take it.
              const double year = magnetic_year(inputs->plan.settings.start_time_unix_ms);
              run.variation_deg = effective_variation_deg(settings->environment, year);
              run.dip_deg = effective_dip_deg(settings->environment, year);
              if (instrument_mode_for(args->environment.mode(), *read) == InstrumentMode::Real)
                run.engine = run_engine(inputs->plan, inputs->profile, options, settings->environment);
              args->json ? print_simulation_json(args->flight, run) : print_simulation_text(args->flight, run);
              return kExitOk;
            });
          }};
}

}  // namespace gyropanel::cli
