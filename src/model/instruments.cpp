// Instrument readings: the flight state turned into needle angles and dial numbers.
#include "gyropanel/model/instruments.hpp"

#include <algorithm>
#include <cmath>

#include "gyropanel/model/units.hpp"

namespace gyropanel {
namespace {

// The ball reaches its stop when the lateral specific force is 15 % of the normal one
// (about 8.5 deg of apparent-gravity tilt), so a clearly uncoordinated turn pins it.
constexpr double kBallFullScaleLateralRatio = 0.15;
constexpr double kBallGain = 1.0 / kBallFullScaleLateralRatio;

}  // namespace

CompassReading read_compass(double heading_deg) {
  CompassReading c;
  c.heading_deg = wrap_360(heading_deg);
  c.sketch_angle_deg = c.heading_deg;
  c.needle_deg = wrap_360(c.heading_deg + 180.0);
  return c;
}

// The horizon is the chord of the dial where the sky sphere's equator would appear: at
// distance r*sin(pitch) below the centre for nose up, half-length r*cos(pitch), then turned
// about the centre so that its right end rises in a right bank (positive roll). In the dial
// frame (x right, y up) that is a counter-clockwise turn by roll, i.e. the header's "-roll"
// measured clockwise the way roll and heading are.
// The seed's Eqs 6-10 differ: x1 = x0 + r cos(chi), y1 = y0 + r sin(chi) keeps full-length
// ends for any roll, and r_beta = r - r sin(beta) shortens the line linearly in sin(beta)
// instead of following the circle; the chord above always has its ends on the rim.
HorizonLine horizon_endpoints(double roll_deg, double pitch_deg, double radius) {
  const double pitch_rad = units::deg_to_rad(std::clamp(pitch_deg, -90.0, 90.0));
  const double roll_rad = units::deg_to_rad(roll_deg);
  const double half = radius * std::cos(pitch_rad);
  const double drop = -radius * std::sin(pitch_rad);  // chord centre's y before the turn
  const double c = std::cos(roll_rad), s = std::sin(roll_rad);
  const auto turn = [&](double x, double y, double& ox, double& oy) {
    ox = x * c - y * s;
    oy = x * s + y * c;
  };
  HorizonLine line{};
  turn(half, drop, line.x1, line.y1);
  turn(-half, drop, line.x2, line.y2);
  return line;
}

TurnSlipReading read_turn_slip(double turn_rate_dps, double lateral_accel_mps2, double normal_accel_mps2) {
  TurnSlipReading r;
  r.turn_rate_std = turn_rate_dps / kStandardRateDps;
  r.needle_deg = std::clamp(r.turn_rate_std, -kTurnNeedleMaxStdRate, kTurnNeedleMaxStdRate) * kStandardRateNeedleDeg;
  // The ball sits where apparent gravity (minus the specific force) pushes it: opposite the
  // lateral specific force. Positive ball = right of centre.
  if (normal_accel_mps2 > 0.0) {
    r.ball = std::clamp(-(lateral_accel_mps2 / normal_accel_mps2) * kBallGain, -1.0, 1.0) + 0.0;  // no -0
  } else if (lateral_accel_mps2 != 0.0) {
    // No floor load (zero g or inverted): nothing holds the ball, it runs to the stop.
    r.ball = lateral_accel_mps2 > 0.0 ? -1.0 : 1.0;
  }
  return r;
}

AltimeterReading read_altimeter(double altitude_m) {
  AltimeterReading a;
  a.altitude_ft = units::m_to_ft(altitude_m);
  a.hundreds_deg = wrap_360(a.altitude_ft / 1000.0 * 360.0);
  a.thousands_deg = wrap_360(a.altitude_ft / 10000.0 * 360.0);
  a.ten_thousands_deg = wrap_360(a.altitude_ft / 100000.0 * 360.0);
  return a;
}

Readings read_instruments(const FlightState& state, const AircraftProfile& profile) {
  Readings r;
  r.t_s = state.t_s;
  r.maneuver = state.maneuver;
  r.compass = read_compass(state.heading_deg);
  r.attitude.roll_deg = state.roll_deg;
  r.attitude.pitch_deg = std::clamp(state.pitch_deg, -90.0, 90.0);
  r.turn_slip = read_turn_slip(state.turn_rate_dps, state.lateral_accel_mps2, state.normal_accel_mps2);
  r.rpm = state.rpm;
  r.altimeter = read_altimeter(state.position.z);
  r.vsi_fpm = units::mps_to_fpm(state.v_vert_mps);
  r.airspeed_kt = units::mps_to_kt(state.tas_mps);
  r.airspeed_kmh = units::mps_to_kmh(state.tas_mps);
  r.mach = state.mach;

  // One fuel dial per tank of the profile; contents come from the state, never below empty.
  r.tank_count = std::min<int>(int(profile.tanks.size()), kMaxTanks);
  const int state_tanks = std::clamp(state.tank_count, 0, kMaxTanks);
  for (int i = 0; i < r.tank_count; ++i) {
    r.fuel_capacity_kg[i] = profile.tanks[i].capacity_kg;
    r.fuel_kg[i] = i < state_tanks ? std::max(0.0, state.fuel_kg[i]) : 0.0;
  }

  r.oat_c = units::kelvin_to_celsius(state.air.temperature_k);
  r.pressure_hpa = units::pa_to_hpa(state.air.pressure_pa);
  r.altitude_m = state.position.z;
  r.vertical_speed_mps = state.v_vert_mps;
  return r;
}

}  // namespace gyropanel
