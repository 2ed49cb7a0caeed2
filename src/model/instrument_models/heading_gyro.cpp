#include "gyropanel/model/instrument_models/heading_gyro.hpp"

#include <cmath>

#include "gyropanel/model/angles.hpp"
#include "gyropanel/model/instrument_models/sensor_dynamics.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel::instrument_models {

void heading_gyro_set(HeadingGyroState& s, double indicated_deg, double magnetic_heading_deg) {
  s.err_deg = wrap_180(indicated_deg - magnetic_heading_deg);
}

void heading_gyro_step(HeadingGyroState& s, const RealInstrumentParams& p, const HeadingGyroInputs& in) {
  s.spin = spin_toward(s.spin, in.suction, in.dt_s, p);
  const double lat = units::deg_to_rad(in.latitude_deg);
  const double drift_dps = (-kEarthRate_dph * std::sin(lat) + p.hi_mechanical_drift_dph) / units::kSecondsPerHour +
                           p.hi_underspin_wander_dpm / units::kSecondsPerMinute * (1.0 - s.spin);
  const double dragged = s.spin < p.hi_stick_spin ? (p.hi_stick_spin - s.spin) / p.hi_stick_spin : 0.0;
  s.err_deg = wrap_180(s.err_deg + (drift_dps - dragged * in.turn_rate_dps) * in.dt_s);
}

double heading_gyro_read_deg(const HeadingGyroState& s, double magnetic_heading_deg) {
  return wrap_360(magnetic_heading_deg + s.err_deg);
}

}  // namespace gyropanel::instrument_models
