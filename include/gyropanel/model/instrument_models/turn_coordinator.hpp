#pragma once
// The electric turn coordinator's needle: gyro factor x (turn rate + turn_roll_rate_gain x
// roll rate), first-order lag, read against its stop at turn_needle_stop_dps; the gyro factor
// is 1 - (1 - spin)^3 (FG turn_indicator.cxx).
#include "gyropanel/model/real_instrument_params.hpp"

namespace gyropanel::instrument_models {

struct TurnCoordinatorState {
  double spin = 1.0;
  double needle_dps = 0.0;  // as a turn rate: 3.0 on the standard-rate mark
};

struct TurnCoordinatorInputs {
  double turn_rate_dps = 0.0;
  double roll_rate_dps = 0.0;
  bool powered = true;  // false after an electrical failure
  double dt_s = 0.0;
};

void turn_coordinator_step(TurnCoordinatorState& s, const RealInstrumentParams& p, const TurnCoordinatorInputs& in);
double turn_needle_read_dps(const TurnCoordinatorState& s, const RealInstrumentParams& p);

}  // namespace gyropanel::instrument_models
