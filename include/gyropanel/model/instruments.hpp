#pragma once
// Instrument readings: pure functions of the flight state, in the units the dials show.
// Gauges draw these numbers and compute nothing physical themselves.
#include <array>

#include "gyropanel/model/aircraft_profile.hpp"
#include "gyropanel/model/angles.hpp"
#include "gyropanel/model/trajectory.hpp"

namespace gyropanel {

// Needle deflection, in degrees from vertical, of the turn needle at standard rate (3 deg/s).
inline constexpr double kStandardRateNeedleDeg = 20.0;
inline constexpr double kStandardRateDps = 3.0;
inline constexpr double kTurnNeedleMaxStdRate = 2.5;  // the needle stops at 2.5x standard rate

struct CompassReading {
  double heading_deg = 0.0;       // heading mod 360, in [0, 360)
  double sketch_angle_deg = 0.0;  // rotation of the airplane sketch on the dial (= heading)
  double needle_deg = 0.0;        // the small needle, opposite the nose: heading + 180 mod 360
};

struct AttitudeReading {
  double roll_deg = 0.0;   // + right wing down, any value (the ball rolls freely)
  double pitch_deg = 0.0;  // + nose up, in [-90, 90]
};

// Eqs 6-10: the horizon line's end points in a dial of the given radius, dial frame with
// x right and y UP, origin at the centre. The line is a chord: offset by r*sin(pitch) below
// the centre for nose up, turned counter-clockwise by +roll (the horizon rises on the right
// in a right bank, roll > 0).
struct HorizonLine {
  double x1, y1, x2, y2;  // (x1,y1) is the right-hand end in level flight
};
HorizonLine horizon_endpoints(double roll_deg, double pitch_deg, double radius);

struct TurnSlipReading {
  double turn_rate_std = 0.0;  // turn rate in standard-rate units, + right
  double needle_deg = 0.0;     // needle deflection from vertical, + right, clamped
  double ball = 0.0;           // slip ball, -1 (left stop) ... 1 (right stop)
};

struct AltimeterReading {
  double altitude_ft = 0.0;
  double hundreds_deg = 0.0;       // long pointer: one turn per 1 000 ft
  double thousands_deg = 0.0;      // short pointer: one turn per 10 000 ft
  double ten_thousands_deg = 0.0;  // thin pointer: one turn per 100 000 ft
};

struct Readings {
  double t_s = 0.0;
  int maneuver = 0;
  CompassReading compass;
  AttitudeReading attitude;
  TurnSlipReading turn_slip;
  double rpm = 0.0;
  AltimeterReading altimeter;
  double vsi_fpm = 0.0;
  double airspeed_kt = 0.0;
  double airspeed_kmh = 0.0;
  double mach = 0.0;
  int tank_count = 0;
  std::array<double, kMaxTanks> fuel_kg{};
  std::array<double, kMaxTanks> fuel_capacity_kg{};
  double oat_c = 0.0;
  double pressure_hpa = 0.0;
  double altitude_m = 0.0;
  double vertical_speed_mps = 0.0;
};

CompassReading read_compass(double heading_deg);
TurnSlipReading read_turn_slip(double turn_rate_dps, double lateral_accel_mps2, double normal_accel_mps2);
AltimeterReading read_altimeter(double altitude_m);
Readings read_instruments(const FlightState& state, const AircraftProfile& profile);

}  // namespace gyropanel
