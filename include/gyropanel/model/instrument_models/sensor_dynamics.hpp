#pragma once
// The dynamics the instrument models share, in one place (as FlightGear's Gyro class and
// JSBSim's FGSensor lag): a first-order lag, exact for a constant input, and a gyro rotor's
// spin following the power it gets.
#include "gyropanel/model/real_instrument_params.hpp"

namespace gyropanel::instrument_models {

// x after dt_s of a first-order lag toward u with time constant tau_s:
// x + (u - x) (1 - e^(-dt / tau)), so 63 % of the way at dt = tau. tau_s <= 0 follows at once.
double lag(double x, double u, double dt_s, double tau_s);

// A rotor's spin in [0, 1] after dt_s toward `power` (the fraction of full power it gets):
// up at gyro_spin_up_per_s x power, down at gyro_spin_down_per_s (FG gyro.cxx).
double spin_toward(double spin, double power, double dt_s, const RealInstrumentParams& p);

}  // namespace gyropanel::instrument_models
