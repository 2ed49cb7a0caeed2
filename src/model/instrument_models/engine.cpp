#include "gyropanel/model/instrument_models/engine.hpp"

#include <algorithm>
#include <cmath>

#include "gyropanel/model/atmosphere.hpp"
#include "gyropanel/model/instrument_models/sensor_dynamics.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel::instrument_models {
namespace {

// Drag of the flight path: the polar on the lift the wing carries, rolling friction on the
// rest of the floor-normal force (the take-off roll).
double drag_n(const RealInstrumentParams& p, double qs, double lift_n) {
  if (!(qs > 0.0)) return 0.0;
  const double cl = lift_n / qs;
  const double cl_wing = std::clamp(cl, -p.cl_max, p.cl_max);
  const double on_wheels = std::max(0.0, lift_n - p.cl_max * qs);
  return qs * (p.cd0 + p.induced_drag_k * cl_wing * cl_wing) + p.rolling_friction * on_wheels;
}

// The fuel the step burns at `flow_kgph`; the tanks run dry within it: the engine stops then.
void burn_fuel(EngineState& s, double flow_kgph, double t_from_s, double dt_s) {
  const double burn = flow_kgph / units::kSecondsPerHour * dt_s;
  if (burn >= s.fuel_kg && flow_kgph > 0.0 && dt_s > 0.0) {
    s.exhausted_at_s = t_from_s + s.fuel_kg / (flow_kgph / units::kSecondsPerHour);
    s.fuel_kg = 0.0;
    s.stopped = true;
  } else {
    s.fuel_kg -= burn;
  }
}

}  // namespace

EngineConstants engine_constants(const RealInstrumentParams& p, const AircraftProfile& profile) {
  EngineConstants c;
  // Propeller: P = K sigma (n^3 - b V n^2), n in rev/s. Full power at rest turns n_s; full
  // power at V_m turns n_m (the profile's rpm_max).
  const double n_s = p.static_rpm_full_power / 60.0;
  const double n_m = profile.rpm_max / 60.0;
  const double p_max_w = p.max_power_kw * 1000.0;
  c.prop_k = n_s > 0.0 ? p_max_w / (n_s * n_s * n_s) : 1.0;
  const double v_m = units::kt_to_mps(p.full_power_rpm_max_speed_kt);
  c.prop_b = (v_m > 0.0 && n_m > 0.0) ? std::max(0.0, (n_m - n_s * n_s * n_s / (n_m * n_m)) / v_m) : 0.0;
  // Thrust: the static thrust at n_s; at V_m full power gives thrust power = eta x shaft power.
  c.thrust_k = n_s > 0.0 ? p.static_thrust_n / (n_s * n_s) : 0.0;
  if (v_m > 0.0 && n_m > 0.0 && c.thrust_k > 0.0)
    c.thrust_b = std::max(0.0, (n_m * n_m - p.prop_efficiency * p_max_w / (v_m * c.thrust_k)) / (v_m * n_m));
  const double n_idle = profile.rpm_idle / 60.0;
  c.idle_power_w = c.prop_k * n_idle * n_idle * n_idle;
  c.initial_fuel_kg = profile.total_initial_fuel_kg();
  c.has_tanks = !profile.tanks.empty();
  c.has_engine = profile.has_engine;
  return c;
}

// The root n >= b v of n^3 - b v n^2 = p / (K sigma). Newton from above converges
// monotonically (the cubic is convex there); a fixed number of iterations keeps it the same on
// every path.
double prop_speed_rps(double p_w, double v_mps, double sigma, double k, double b) {
  const double bv = b * std::max(0.0, v_mps);
  const double c = (sigma > 0.0 && k > 0.0) ? std::max(0.0, p_w) / (k * sigma) : 0.0;
  if (c <= 0.0) return bv;
  double n = bv + std::cbrt(c);
  for (int i = 0; i < 40; ++i) {
    const double f = n * n * (n - bv) - c;
    const double d = n * (3.0 * n - 2.0 * bv);
    if (d <= 0.0) break;
    const double next = n - f / d;
    if (!(next < n)) break;  // converged (from above)
    n = next;
  }
  return n;
}

double power_available_w(const RealInstrumentParams& p, double density_kgm3) {
  return p.max_power_kw * 1000.0 * std::max(0.0, 1.132 * density_kgm3 / isa::kRho0_kgm3 - 0.132);
}

double prop_thrust_n(double n_rps, double v_mps, double sigma, double k_t, double b_t) {
  return k_t * sigma * n_rps * (n_rps - b_t * std::max(0.0, v_mps));
}

double throttle_power_w(const RealInstrumentParams& p, const EngineConstants& c, double throttle, double density_kgm3) {
  const double available = std::max(c.idle_power_w, power_available_w(p, density_kgm3));
  const double open = std::isfinite(throttle) ? std::clamp(throttle, 0.0, 1.0) : 0.0;
  return c.idle_power_w + open * (available - c.idle_power_w);
}

PropellerPoint propeller_at(const RealInstrumentParams& p, const EngineConstants& c, double throttle, double tas_mps,
                            double density_kgm3) {
  PropellerPoint out;
  if (!c.has_engine) return out;
  const double sigma = density_kgm3 / isa::kRho0_kgm3;
  out.power_w = throttle_power_w(p, c, throttle, density_kgm3);
  const double n = prop_speed_rps(out.power_w, tas_mps, sigma, c.prop_k, c.prop_b);
  out.rpm = 60.0 * n;
  out.thrust_n = prop_thrust_n(n, tas_mps, sigma, c.thrust_k, c.thrust_b);
  return out;
}

EnginePoint engine_point(const RealInstrumentParams& p, const EngineConstants& c, const EngineInputs& in,
                         bool stopped) {
  const double v = in.tas_mps;
  const double rho = in.density_kgm3;
  const double qs = 0.5 * rho * v * v * p.wing_area_m2;
  const double lift = p.mass_kg * in.normal_specific_force_mps2;  // the floor-normal force the flight needs
  const double drag = drag_n(p, qs, lift);
  const double climb_w = p.mass_kg * isa::kG0_mps2 * in.v_vert_mps;
  const double accel_w = p.mass_kg * (in.v_hor_mps * in.a_hor_mps2 + in.v_vert_mps * in.a_vert_mps2);
  const double required_w = (drag * v + climb_w + accel_w) / p.prop_efficiency;
  const double available_w = std::max(c.idle_power_w, power_available_w(p, rho));
  EnginePoint e;
  if (stopped || !c.has_engine) return e;
  if (std::isfinite(in.throttle))
    e.power_w = throttle_power_w(p, c, in.throttle, rho);  // flown: the pilot's throttle
  else
    e.power_w = in.take_off_roll ? available_w : std::clamp(required_w, c.idle_power_w, available_w);
  e.flow_kgph = p.bsfc_kg_per_kwh * e.power_w / 1000.0;
  return e;
}

EngineState engine_start(const RealInstrumentParams& p, const EngineConstants& c, const EngineInputs& in) {
  EngineState s;
  s.fuel_kg = c.initial_fuel_kg;
  if (c.has_tanks && c.initial_fuel_kg <= 0.0) {
    s.stopped = true;
    s.exhausted_at_s = 0.0;
  }
  const EnginePoint e = engine_point(p, c, in, s.stopped);
  s.power_w = e.power_w;
  s.flow_kgph = e.flow_kgph;
  s.rpm = 60.0 * prop_speed_rps(s.power_w, in.tas_mps, in.density_kgm3 / isa::kRho0_kgm3, c.prop_k, c.prop_b);
  return s;
}

void engine_step(EngineState& s, const RealInstrumentParams& p, const EngineConstants& c, const EngineInputs& in,
                 double t_from_s, double dt_s) {
  EnginePoint e = engine_point(p, c, in, s.stopped);
  if (!s.stopped && c.has_tanks) burn_fuel(s, e.flow_kgph, t_from_s, dt_s);
  if (s.stopped) e = EnginePoint{};
  s.power_w = e.power_w;
  s.flow_kgph = e.flow_kgph;
  const double sigma = in.density_kgm3 / isa::kRho0_kgm3;
  s.rpm = lag(s.rpm, 60.0 * prop_speed_rps(e.power_w, in.tas_mps, sigma, c.prop_k, c.prop_b), dt_s, p.rpm_lag_s);
}

EngineReading engine_read(const EngineState& s, const EngineConstants& c, const AircraftProfile& profile) {
  EngineReading r;
  r.rpm = s.rpm;
  r.flow_kgph = s.flow_kgph;
  r.fuel_kg = s.fuel_kg;
  r.tank_count = std::min<int>(int(profile.tanks.size()), kMaxTanks);
  for (int i = 0; i < r.tank_count; ++i)
    r.tank_fuel_kg[std::size_t(i)] =
        c.initial_fuel_kg > 0.0 ? profile.tanks[std::size_t(i)].initial_kg * (s.fuel_kg / c.initial_fuel_kg) : 0.0;
  return r;
}

}  // namespace gyropanel::instrument_models
