#include <cstdio>

#include "gyropanel/cli/commands.hpp"
#include "gyropanel/cli/lesson_inputs.hpp"
#include "gyropanel/lesson/answer_key.hpp"
#include "gyropanel/lesson/lesson_reader.hpp"

namespace gyropanel::cli {

void SimulationFlags::add_to(CommandBuilder& command, bool with_steps) {
  command
      .option("--aircraft", aircraft_path,
              "Aircraft: trainer, glider, fast-trainer or a profile file (TOML); default: the table's "
              "'#! aircraft' setting, else trainer")
      .aircraft_name_or_file();
  if (with_steps)
    command.option("--steps", steps_per_maneuver, "Steps per maneuver n_p (dt = T / n_p)")
        .in_range(1, 100'000'000)
        .show_default();
  command.option("--integrator", integrator, "Integration scheme: euler (the seed's), rk4 or exact")
      .one_of({"euler", "rk4", "exact"})
      .show_default();
}

SimOptions SimulationFlags::options() const {
  return SimOptions{steps_per_maneuver, parse_integrator(integrator).value_or(Integrator::Euler)};
}

}  // namespace gyropanel::cli

// A lesson where a flight goes (lesson_inputs.hpp).
namespace gyropanel::cli {

std::optional<FlightInputs> load_flight_or_lesson(const std::string& path, const std::string& aircraft_path) {
  if (!lesson::is_lesson_path(path)) {
    std::optional<LoadedInputs> inputs = load_inputs(path, aircraft_path);
    if (!inputs) return std::nullopt;
    return FlightInputs{std::move(*inputs), std::nullopt};
  }
  lesson::LessonReadResult read = lesson::read_lesson_file(path);
  std::vector<Diagnostic> diagnostics = std::move(read.diagnostics);
  std::optional<FlightPlan> plan;
  if (read.lesson) plan = lesson::lesson_flight_plan(*read.lesson, diagnostics);
  for (const Diagnostic& d : diagnostics) std::fprintf(stderr, "%s\n", format_diagnostic(d).c_str());
  if (!plan) return std::nullopt;
  // The aircraft as for a table (its messages printed by load_inputs' reader).
  std::optional<LoadedInputs> inputs = load_inputs(read.lesson->flight_path, aircraft_path);
  if (!inputs) return std::nullopt;
  inputs->plan = std::move(*plan);
  return FlightInputs{std::move(*inputs), std::move(read.lesson)};
}

InstrumentMode instrument_mode_for(InstrumentMode command_line, const FlightInputs& inputs) {
  if (!inputs.lesson || command_line == InstrumentMode::Ideal) return command_line;
  return inputs.lesson->mode;
}

}  // namespace gyropanel::cli
