#include "gyropanel/cli/commands.hpp"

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
