// The real engine and fuel over a whole flight (engine_run.hpp).
#include "gyropanel/cli/engine_run.hpp"

#include <algorithm>
#include <memory>

#include "gyropanel/model/real_instruments.hpp"
#include "gyropanel/model/trajectory.hpp"

namespace gyropanel::cli {

EngineRun run_engine(const FlightPlan& plan, const AircraftProfile& profile, const SimOptions& options,
                     const FlightEnvironment& environment) {
  // The engine reads speeds from the table's profiles and only the height from the grid, so a
  // coarser grid changes its figures by far less than they are printed to.
  SimOptions grid = options;
  const long long maneuvers = std::max(1, plan.maneuver_count());
  grid.steps_per_maneuver =
      int(std::min<long long>(options.steps_per_maneuver, std::max(1LL, kEngineRunMaxSamples / maneuvers)));
  const auto trajectory = std::make_shared<const Trajectory>(plan, profile, grid);
  RealInstruments instruments(trajectory, environment, profile.instrument_params, InstrumentMode::Real);
  EngineRun run;
  if (instruments.fell_back_to_ideal()) {
    run.ran = false;
    return run;
  }
  const RealReadings end = instruments.evaluate_at(trajectory->duration_s());
  run.steps_per_maneuver = grid.steps_per_maneuver;
  run.fuel_left_kg = end.fuel_ind_kg;
  run.fuel_used_kg = profile.total_initial_fuel_kg() - end.fuel_ind_kg;
  run.exhausted_at_s = instruments.fuel_exhausted_at_s();
  if (run.exhausted_at_s) run.exhausted_in_maneuver = trajectory->state_at(*run.exhausted_at_s).maneuver;
  return run;
}

}  // namespace gyropanel::cli
