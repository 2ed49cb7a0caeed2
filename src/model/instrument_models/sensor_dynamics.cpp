#include "gyropanel/model/instrument_models/sensor_dynamics.hpp"

#include <algorithm>
#include <cmath>

namespace gyropanel::instrument_models {

double lag(double x, double u, double dt_s, double tau_s) {
  if (tau_s <= 0.0) return u;
  return x + (u - x) * -std::expm1(-dt_s / tau_s);
}

double spin_toward(double spin, double power, double dt_s, const RealInstrumentParams& p) {
  if (spin < power) return std::min(power, spin + p.gyro_spin_up_per_s * power * dt_s);
  return std::max(power, spin - p.gyro_spin_down_per_s * dt_s);
}

}  // namespace gyropanel::instrument_models
