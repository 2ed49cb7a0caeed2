#include "gyropanel/model/instrument_models/turn_coordinator.hpp"

#include <algorithm>

#include "gyropanel/model/instrument_models/sensor_dynamics.hpp"

namespace gyropanel::instrument_models {

void turn_coordinator_step(TurnCoordinatorState& s, const RealInstrumentParams& p, const TurnCoordinatorInputs& in) {
  s.spin = spin_toward(s.spin, in.powered ? 1.0 : 0.0, in.dt_s, p);
  const double lost = 1.0 - s.spin;
  const double gyro_factor = 1.0 - lost * lost * lost;
  s.needle_dps = lag(s.needle_dps, gyro_factor * (in.turn_rate_dps + p.turn_roll_rate_gain * in.roll_rate_dps), in.dt_s,
                     p.turn_lag_s);
}

double turn_needle_read_dps(const TurnCoordinatorState& s, const RealInstrumentParams& p) {
  return std::clamp(s.needle_dps, -p.turn_needle_stop_dps, p.turn_needle_stop_dps);
}

}  // namespace gyropanel::instrument_models
