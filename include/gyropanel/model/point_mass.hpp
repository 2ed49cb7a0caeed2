#pragma once
// The point-mass aircraft a trainee flies (docs/flying.md): wind axes, coordinated turns,
//   V' = (T - D)/m - g sin(gamma), gamma' = (g/V)(n cos(phi) - cos(gamma)),
//   psi' = g n sin(phi) / (V cos(gamma)),
// with the profile's drag polar, mass and wing area. The controls are rates: the aileron
// commands a roll rate (the bank holds when it is centred), the elevator a rate of the
// flight-path angle (the path holds when it is centred); the load factor that rate needs is
// held within the airframe's limits and what CL max can give (beyond it the aircraft is
// stalled: the lift is capped, so the nose drops). Fixed step, deterministic.
#include "gyropanel/model/aircraft_profile.hpp"
#include "gyropanel/model/instrument_models/engine.hpp"
#include "gyropanel/model/real_instrument_params.hpp"
#include "gyropanel/model/vec3.hpp"

namespace gyropanel {

// What the pilot holds: FlightGear's signs. aileron +1 rolls right, elevator +1 is the stick
// forward (nose down), throttle 0..1.
struct FlyControls {
  double aileron = 0.0;   // -1 .. 1
  double elevator = 0.0;  // -1 .. 1
  double throttle = 0.0;  // 0 .. 1
};

struct PointMassAircraft {
  double mass_kg = 0.0;
  double wing_area_m2 = 0.0;
  double cd0 = 0.0;
  double induced_drag_k = 0.0;
  double cl_max = 0.0;
  double roll_rate_dps = 15.0;      // at full aileron: the profile's roll rate
  double path_rate_dps = 10.0;      // flight-path angle rate at full elevator
  double load_factor_max = 3.8;     // the profile's limit load factors
  double load_factor_min = -1.52;   // (instruments.load_factor_max, load_factor_min)
  double lift_slope_per_rad = 4.9;  // dCL/dalpha, for the pitch attitude only (a light aircraft's)
  bool has_engine = true;
  // The engine and fixed-pitch propeller the real instruments use (engine.hpp): the thrust,
  // the RPM dial and the fuel burn of a flown flight come from the same propeller.
  RealInstrumentParams engine_params;
  instrument_models::EngineConstants engine;
};

PointMassAircraft point_mass_aircraft(const AircraftProfile& profile);

struct PointMassState {
  double t_s = 0.0;
  Vec3 position_m;  // x north, y east, z up, above the field
  double tas_mps = 0.0;
  double path_angle_rad = 0.0;  // gamma, + climbing
  double heading_rad = 0.0;     // psi, clockwise from north, not wrapped
  double bank_rad = 0.0;        // phi, + right wing down, in (-pi, pi]
  // Of the last step (set by point_mass_step and point_mass_trim):
  double load_factor = 1.0;
  double alpha_rad = 0.0;
  bool stalled = false;
  double throttle = 0.0;
};

// The thrust the propeller gives at `throttle` (0..1), at tas_mps in air of density_kgm3: the
// real instruments' propeller (instrument_models::propeller_at). The one place the model takes
// its thrust from; none without an engine.
double point_mass_thrust_n(const PointMassAircraft& a, double throttle, double tas_mps, double density_kgm3);

// The throttle (0..1) at which the propeller gives thrust_n (0 if idle gives it, 1 if full
// throttle does not).
double point_mass_throttle_for_thrust(const PointMassAircraft& a, double thrust_n, double tas_mps, double density_kgm3);

// Drag at load factor n.
double point_mass_drag_n(const PointMassAircraft& a, double tas_mps, double density_kgm3, double load_factor);

// The 1 g stall speed (TAS) in air of density_kgm3.
double stall_speed_mps(const PointMassAircraft& a, double density_kgm3);

// Air density at a height above a field of field_elevation_m (the ISA).
double point_mass_density_kgm3(double field_elevation_m, double z_m);

// The model's fixed step.
inline constexpr double kPointMassStepS = 0.01;

// One step of kPointMassStepS (the fourth-order Runge-Kutta scheme, the controls held). The
// field (z = 0) holds the aircraft up: on it the path is level and nothing is stalled.
void point_mass_step(PointMassState& s, const PointMassAircraft& a, const FlyControls& c, double field_elevation_m);

// Trimmed at `tas_mps`, wings level: level flight at the throttle where thrust equals drag, or,
// when full throttle cannot hold the speed level (a glider), the steady glide at full throttle.
PointMassState point_mass_trim(const PointMassAircraft& a, Vec3 position_m, double tas_mps, double heading_rad,
                               double field_elevation_m);

// A state flying as given (the replay's state at a time, say), its angle of attack and stall
// flag those of centred controls; throttle as given.
PointMassState point_mass_state(const PointMassAircraft& a, Vec3 position_m, double tas_mps, double path_angle_rad,
                                double heading_rad, double bank_rad, double throttle, double field_elevation_m);

// Pitch attitude: the flight path plus the angle of attack.
double pitch_rad(const PointMassState& s);

}  // namespace gyropanel
