#pragma once
// The engine, its fixed-pitch propeller and the fuel. Shaft power required =
// (D V + m g v_vert + m V dV/dt) / eta_prop with D = q S (CD0 + k CL^2) (+ rolling friction on
// the part of the weight the wing does not carry); the engine gives that power between idle
// and the power available (Gagg-Ferrar), fuel flow = BSFC x power; RPM from the propeller's
// power absorption (real_instrument_params.hpp), first-order lag. On the take-off roll (a maneuver
// from below the stall speed, at the field's level, not climbing, speeding up) the throttle is fully open, as a pilot
// sets it: full power, so the RPM reads the static RPM from the first second and climbs with speed. Dry tanks: the
// engine stops (power 0, the propeller windmills), at the time found within the step. The propeller's thrust
// (propeller_at) follows a thrust coefficient falling linearly with advance ratio J = V / (n D), as its power
// coefficient does: the linear C_T(J), C_P(J) model of a fixed-pitch propeller (McCormick, Aerodynamics, Aeronautics
// and Flight Mechanics, 2nd ed. 1995, ch. 6; Gudmundsson, General Aviation Aircraft Design, 2014, ch. 14).
#include <array>
#include <limits>

#include "gyropanel/model/aircraft_profile.hpp"
#include "gyropanel/model/real_instrument_params.hpp"

namespace gyropanel::instrument_models {

// The constants of the aircraft's engine, propeller and tanks.
struct EngineConstants {
  double prop_k = 0.0;  // P = K sigma (n^3 - b V n^2), n in rev/s
  double prop_b = 0.0;
  double thrust_k = 0.0;  // T = K_T sigma (n^2 - b_T V n), n in rev/s
  double thrust_b = 0.0;
  double idle_power_w = 0.0;
  double initial_fuel_kg = 0.0;
  bool has_tanks = false;
  bool has_engine = true;  // false for a glider (AircraftProfile::has_engine): no power, RPM 0, no flow
};

struct EngineState {
  double rpm = 0.0;
  double power_w = 0.0;
  double flow_kgph = 0.0;
  double fuel_kg = 0.0;
  bool stopped = false;
  double exhausted_at_s = std::numeric_limits<double>::quiet_NaN();
};

struct EngineInputs {
  double tas_mps = 0.0;
  double density_kgm3 = 0.0;
  double normal_specific_force_mps2 = 0.0;  // -f_body.z: what the floor-normal force needs per kg
  double v_hor_mps = 0.0;
  double v_vert_mps = 0.0;
  double a_hor_mps2 = 0.0;
  double a_vert_mps2 = 0.0;
  bool take_off_roll = false;  // on the field, not climbing, speeding up: full throttle
  // The pilot's throttle when it is known (a flight being flown): its power, whatever the path
  // needs. NaN: the power the path needs (a table's flight).
  double throttle = std::numeric_limits<double>::quiet_NaN();
};

// The propeller at a throttle setting: the shaft power (idle at 0, the power available at 1),
// the RPM that absorbs it and the thrust it gives (negative when windmilling).
struct PropellerPoint {
  double thrust_n = 0.0;
  double rpm = 0.0;
  double power_w = 0.0;
};

// What the engine gives at one instant: the power the flight needs, held between idle and the
// power available (0 once stopped, and always without an engine), and the fuel flow it burns.
struct EnginePoint {
  double power_w = 0.0;
  double flow_kgph = 0.0;
};

struct EngineReading {
  double rpm = 0.0;
  double flow_kgph = 0.0;
  double fuel_kg = 0.0;
  int tank_count = 0;
  std::array<double, kMaxTanks> tank_fuel_kg{};  // drawn in proportion
};

// Full power at rest turns static_rpm_full_power; full power at full_power_rpm_max_speed_kt
// turns the profile's rpm_max.
EngineConstants engine_constants(const RealInstrumentParams& p, const AircraftProfile& profile);
// The shaft power the engine can give in air of that density (Gagg-Ferrar).
double power_available_w(const RealInstrumentParams& p, double density_kgm3);
// The shaft power at throttle 0 .. 1 (clamped; NaN reads as 0): idle at 0, the power available
// at 1, linear between.
double throttle_power_w(const RealInstrumentParams& p, const EngineConstants& c, double throttle, double density_kgm3);
// The steady propeller at throttle 0 .. 1 (clamped), TAS and density; nothing without an engine.
// This is the thrust a flight model integrates; the engine's RPM at full throttle is its rpm.
PropellerPoint propeller_at(const RealInstrumentParams& p, const EngineConstants& c, double throttle, double tas_mps,
                            double density_kgm3);
// The thrust (N) of the propeller turning n_rps at v_mps in air of relative density sigma.
double prop_thrust_n(double n_rps, double v_mps, double sigma, double k_t, double b_t);
// The propeller's speed (rev/s) absorbing p_w at v_mps in air of relative density sigma.
double prop_speed_rps(double p_w, double v_mps, double sigma, double k, double b);
EnginePoint engine_point(const RealInstrumentParams& p, const EngineConstants& c, const EngineInputs& in, bool stopped);
// The engine at its equilibrium of the first instant: full tanks (stopped if there are tanks
// and they are empty), the power and flow of engine_point and the RPM that absorbs it.
EngineState engine_start(const RealInstrumentParams& p, const EngineConstants& c, const EngineInputs& in);
// The step from t_from_s to t_from_s + dt_s, with the inputs of its end.
void engine_step(EngineState& s, const RealInstrumentParams& p, const EngineConstants& c, const EngineInputs& in,
                 double t_from_s, double dt_s);
EngineReading engine_read(const EngineState& s, const EngineConstants& c, const AircraftProfile& profile);

}  // namespace gyropanel::instrument_models
