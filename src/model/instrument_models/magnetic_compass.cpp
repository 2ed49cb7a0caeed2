#include "gyropanel/model/instrument_models/magnetic_compass.hpp"

#include <cmath>

#include "gyropanel/model/angles.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel::instrument_models {

double compass_target_deg(const Frames& frames, double variation_deg, double dip_deg) {
  // The card's plane is normal to the apparent gravity; in free fall it stays level.
  const double fn = norm(frames.f_ned_mps2);
  const Vec3 down = fn > 1e-9 ? (-1.0 / fn) * frames.f_ned_mps2 : Vec3{0.0, 0.0, 1.0};
  const double mu = units::deg_to_rad(dip_deg);
  const double dec = units::deg_to_rad(variation_deg);
  const Vec3 b{std::cos(mu) * std::cos(dec), std::cos(mu) * std::sin(dec), std::sin(mu)};
  const Vec3 m = b - dot(b, down) * down;
  const Vec3 n = frames.x_body - dot(frames.x_body, down) * down;
  return wrap_360(units::rad_to_deg(std::atan2(dot(cross(m, n), down), dot(m, n))));
}

CompassState compass_start(double target_deg) { return CompassState{target_deg, 0.0}; }

void compass_step(CompassState& s, const RealInstrumentParams& p, double target_deg, double dt_s) {
  const double wn = 2.0 * units::kPi / p.compass_period_s;
  const double e = wrap_180(target_deg - s.card_deg);
  s.card_rate_dps += (wn * wn * e - 2.0 * p.compass_damping * wn * s.card_rate_dps) * dt_s;
  s.card_deg = wrap_360(s.card_deg + s.card_rate_dps * dt_s);
}

double compass_read_deg(const CompassState& s) { return wrap_360(s.card_deg); }

}  // namespace gyropanel::instrument_models
