#include "gyropanel/cli/commands.hpp"

namespace gyropanel::cli {

void SimulationFlags::add_to(CLI::App& command, bool with_steps) {
  command.add_option("--aircraft", aircraft_path, "Aircraft profile (TOML); default: the built-in one");
  if (with_steps)
    command.add_option("--steps", steps_per_maneuver, "Steps per maneuver n_p (dt = T / n_p)")
        ->check(CLI::Range(1, 100'000'000))
        ->capture_default_str();
  command.add_option("--integrator", integrator, "Integration scheme: euler (the seed's), rk4 or exact")
      ->check(CLI::IsMember({"euler", "rk4", "exact"}))
      ->capture_default_str();
}

SimOptions SimulationFlags::options() const {
  return SimOptions{steps_per_maneuver, parse_integrator(integrator).value_or(Integrator::Euler)};
}

}  // namespace gyropanel::cli
