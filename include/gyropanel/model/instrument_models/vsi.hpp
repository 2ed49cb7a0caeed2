#pragma once
// The vertical speed indicator: the case's pressure altitude lags the static port's with time
// constant vsi_lag_s (integrated exactly for an input linear over the step); the needle shows
// (H_static - H_case) / tau, so a steady climb reads its rate after a first-order rise (63 %
// at tau). Pressure altitude, not pressure, so the needle reads the rate of change of
// standard-setting indicated altitude and does not move when the Kollsman knob turns.
#include "gyropanel/model/real_instrument_params.hpp"

namespace gyropanel::instrument_models {

struct VsiState {
  double case_alt_m = 0.0;    // the case's lagged pressure altitude
  double static_alt_m = 0.0;  // the static port's pressure altitude at the last step
};

// At rest: the case at the static port's pressure altitude.
VsiState vsi_start(double static_alt_m);
void vsi_step(VsiState& s, const RealInstrumentParams& p, double static_alt_m, double dt_s);
double vsi_read_fpm(const VsiState& s, const RealInstrumentParams& p, double static_alt_m);

}  // namespace gyropanel::instrument_models
