#include "gyropanel/model/instrument_models/frames.hpp"

#include <cmath>

#include "gyropanel/model/atmosphere.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel::instrument_models {

Frames frames_of(const FlightPathInputs& in) {
  const double psi = units::deg_to_rad(in.heading_deg);
  const double th = units::deg_to_rad(in.pitch_deg);
  const double ph = units::deg_to_rad(in.bank_deg);
  const double cps = std::cos(psi);
  const double sps = std::sin(psi);
  const double cth = std::cos(th);
  const double sth = std::sin(th);
  const double cph = std::cos(ph);
  const double sph = std::sin(ph);
  const Vec3 along{cps, sps, 0.0};
  const Vec3 right{-sps, cps, 0.0};
  const double omega = units::deg_to_rad(in.turn_rate_dps);
  const Vec3 a = in.a_hor_mps2 * along + (in.v_hor_mps * omega) * right + Vec3{0.0, 0.0, -in.a_vert_mps2};
  Frames f;
  f.f_ned_mps2 = a - Vec3{0.0, 0.0, isa::kG0_mps2};
  const Vec3 xb{cth * cps, cth * sps, -sth};
  const Vec3 yb{sph * sth * cps - cph * sps, sph * sth * sps + cph * cps, sph * cth};
  const Vec3 zb{cph * sth * cps + sph * sps, cph * sth * sps - sph * cps, cph * cth};
  f.f_body_mps2 = {dot(xb, f.f_ned_mps2), dot(yb, f.f_ned_mps2), dot(zb, f.f_ned_mps2)};
  f.x_body = xb;
  return f;
}

}  // namespace gyropanel::instrument_models
