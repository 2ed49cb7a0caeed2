// The point-mass aircraft (point_mass.hpp): the equations of motion in wind axes, the load
// factor the controls ask for held within the limits, one RK4 step, and the trim.
#include "gyropanel/model/point_mass.hpp"

#include <algorithm>
#include <cmath>

#include "gyropanel/model/atmosphere.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel {
namespace {

constexpr double kG = isa::kG0_mps2;
constexpr double kMinSpeedMps = 1.0;                           // the divisions by V never see less
constexpr double kMaxPathAngleRad = 85.0 * units::kRadPerDeg;  // no loops: the path stays off the vertical

// The time derivative of the state's integrated part.
struct Rates {
  double tas = 0.0, path = 0.0, heading = 0.0, bank = 0.0;
  Vec3 position;
};

struct Lift {
  double load_factor = 1.0;
  bool stalled = false;
};

double dynamic_pressure_pa(double tas_mps, double density_kgm3) { return 0.5 * density_kgm3 * tas_mps * tas_mps; }

// The load factor the elevator asks for (its path-angle rate), held within the airframe's
// limits and within what CL max gives at this speed (beyond that: stalled).
Lift lift_for(const PointMassAircraft& a, const PointMassState& s, const FlyControls& c, double density_kgm3) {
  const double v = std::max(s.tas_mps, kMinSpeedMps);
  const double path_rate_rps = -std::clamp(c.elevator, -1.0, 1.0) * a.path_rate_dps * units::kRadPerDeg;
  const double cos_bank = std::cos(s.bank_rad);
  const double wanted = v * path_rate_rps / kG + std::cos(s.path_angle_rad);
  // Knife edge: no load factor turns the path; ask for the limit on the wanted side.
  const double n_wanted = std::abs(cos_bank) < 1e-6 ? std::copysign(1e6, wanted * cos_bank) : wanted / cos_bank;
  const double n_aero = dynamic_pressure_pa(v, density_kgm3) * a.wing_area_m2 * a.cl_max / (a.mass_kg * kG);
  Lift l;
  l.stalled = std::abs(n_wanted) > n_aero;
  l.load_factor = std::clamp(n_wanted, std::max(a.load_factor_min, -n_aero), std::min(a.load_factor_max, n_aero));
  return l;
}

Rates rates_of(const PointMassAircraft& a, const PointMassState& s, const FlyControls& c, double field_elevation_m) {
  const double rho = point_mass_density_kgm3(field_elevation_m, s.position_m.z);
  const double v = std::max(s.tas_mps, kMinSpeedMps);
  const Lift lift = lift_for(a, s, c, rho);
  const double n = lift.load_factor;
  const double cos_path = std::cos(s.path_angle_rad), sin_path = std::sin(s.path_angle_rad);
  Rates r;
  const double thrust = point_mass_thrust_n(a, c.throttle, s.tas_mps, rho);
  r.tas = (thrust - point_mass_drag_n(a, s.tas_mps, rho, n)) / a.mass_kg - kG * sin_path;
  r.path = kG / v * (n * std::cos(s.bank_rad) - cos_path);
  r.heading = kG * n * std::sin(s.bank_rad) / (v * std::max(cos_path, 1e-3));
  r.bank = std::clamp(c.aileron, -1.0, 1.0) * a.roll_rate_dps * units::kRadPerDeg;
  r.position = Vec3{s.tas_mps * cos_path * std::cos(s.heading_rad), s.tas_mps * cos_path * std::sin(s.heading_rad),
                    s.tas_mps * sin_path};
  return r;
}

PointMassState advanced(const PointMassState& s, const Rates& r, double dt_s) {
  PointMassState out = s;
  out.tas_mps += r.tas * dt_s;
  out.path_angle_rad += r.path * dt_s;
  out.heading_rad += r.heading * dt_s;
  out.bank_rad += r.bank * dt_s;
  out.position_m += r.position * dt_s;
  return out;
}

// Angle of attack and the stall flag for the state as it now is.
void set_attitude(PointMassState& s, const PointMassAircraft& a, const FlyControls& c, double field_elevation_m) {
  const double rho = point_mass_density_kgm3(field_elevation_m, s.position_m.z);
  const Lift lift = lift_for(a, s, c, rho);
  const double v = std::max(s.tas_mps, kMinSpeedMps);
  const double cl = lift.load_factor * a.mass_kg * kG / (dynamic_pressure_pa(v, rho) * a.wing_area_m2);
  s.load_factor = lift.load_factor;
  s.stalled = lift.stalled;
  s.alpha_rad = cl / a.lift_slope_per_rad;
  s.throttle = std::clamp(c.throttle, 0.0, 1.0);
}

}  // namespace

PointMassAircraft point_mass_aircraft(const AircraftProfile& profile) {
  const RealInstrumentParams& p = profile.instrument_params;
  PointMassAircraft a;
  a.mass_kg = p.mass_kg;
  a.wing_area_m2 = p.wing_area_m2;
  a.cd0 = p.cd0;
  a.induced_drag_k = p.induced_drag_k;
  a.cl_max = p.cl_max;
  a.roll_rate_dps = p.roll_rate_dps;
  a.load_factor_max = p.load_factor_max;
  a.load_factor_min = p.load_factor_min;
  a.has_engine = profile.has_engine;
  a.engine_params = p;
  a.engine = instrument_models::engine_constants(p, profile);
  return a;
}

double point_mass_drag_n(const PointMassAircraft& a, double tas_mps, double density_kgm3, double load_factor) {
  const double q_s = dynamic_pressure_pa(std::max(tas_mps, kMinSpeedMps), density_kgm3) * a.wing_area_m2;
  const double cl = load_factor * a.mass_kg * kG / q_s;
  return q_s * (a.cd0 + a.induced_drag_k * cl * cl);
}

double stall_speed_mps(const PointMassAircraft& a, double density_kgm3) {
  return std::sqrt(2.0 * a.mass_kg * kG / (density_kgm3 * a.wing_area_m2 * a.cl_max));
}

double point_mass_density_kgm3(double field_elevation_m, double z_m) {
  return isa_at(field_elevation_m + z_m).density_kgm3;
}

void point_mass_step(PointMassState& s, const PointMassAircraft& a, const FlyControls& c, double field_elevation_m) {
  const double h = kPointMassStepS;
  const Rates k1 = rates_of(a, s, c, field_elevation_m);
  const Rates k2 = rates_of(a, advanced(s, k1, h / 2.0), c, field_elevation_m);
  const Rates k3 = rates_of(a, advanced(s, k2, h / 2.0), c, field_elevation_m);
  const Rates k4 = rates_of(a, advanced(s, k3, h), c, field_elevation_m);
  Rates sum;
  sum.tas = k1.tas + 2.0 * k2.tas + 2.0 * k3.tas + k4.tas;
  sum.path = k1.path + 2.0 * k2.path + 2.0 * k3.path + k4.path;
  sum.heading = k1.heading + 2.0 * k2.heading + 2.0 * k3.heading + k4.heading;
  sum.bank = k1.bank + 2.0 * k2.bank + 2.0 * k3.bank + k4.bank;
  sum.position = k1.position + 2.0 * k2.position + 2.0 * k3.position + k4.position;
  s = advanced(s, sum, h / 6.0);
  s.t_s += h;
  s.tas_mps = std::max(s.tas_mps, 0.0);
  s.path_angle_rad = std::clamp(s.path_angle_rad, -kMaxPathAngleRad, kMaxPathAngleRad);
  s.bank_rad = std::remainder(s.bank_rad, 2.0 * units::kPi);
  // The field: the aircraft rolls on it (no wheels' friction modelled) until the wing lifts it.
  const bool on_ground = s.position_m.z <= 0.0 && s.path_angle_rad <= 0.0;
  if (on_ground) {
    s.position_m.z = 0.0;
    s.path_angle_rad = 0.0;
  }
  set_attitude(s, a, c, field_elevation_m);
  if (on_ground) s.stalled = false;
}

PointMassState point_mass_trim(const PointMassAircraft& a, Vec3 position_m, double tas_mps, double heading_rad,
                               double field_elevation_m) {
  PointMassState s;
  s.position_m = position_m;
  s.tas_mps = tas_mps;
  s.heading_rad = heading_rad;
  const double rho = point_mass_density_kgm3(field_elevation_m, position_m.z);
  const double full_n = point_mass_thrust_n(a, 1.0, tas_mps, rho);
  FlyControls c;
  c.throttle = a.has_engine ? 1.0 : 0.0;
  const double level_drag_n = point_mass_drag_n(a, tas_mps, rho, 1.0);
  if (full_n >= level_drag_n) {
    c.throttle = point_mass_throttle_for_thrust(a, level_drag_n, tas_mps, rho);
  } else {
    // The steady glide: sin(gamma) = (T - D) / (m g), with D at n = cos(gamma).
    for (int i = 0; i < 50; ++i) {
      const double drag_n = point_mass_drag_n(a, tas_mps, rho, std::cos(s.path_angle_rad));
      s.path_angle_rad = std::asin(std::clamp((full_n - drag_n) / (a.mass_kg * kG), -1.0, 1.0));
    }
  }
  set_attitude(s, a, c, field_elevation_m);
  return s;
}

PointMassState point_mass_state(const PointMassAircraft& a, Vec3 position_m, double tas_mps, double path_angle_rad,
                                double heading_rad, double bank_rad, double throttle, double field_elevation_m) {
  PointMassState s;
  s.position_m = position_m;
  s.tas_mps = tas_mps;
  s.path_angle_rad = std::clamp(path_angle_rad, -kMaxPathAngleRad, kMaxPathAngleRad);
  s.heading_rad = heading_rad;
  s.bank_rad = std::remainder(bank_rad, 2.0 * units::kPi);
  set_attitude(s, a, FlyControls{0.0, 0.0, throttle}, field_elevation_m);
  return s;
}

double pitch_rad(const PointMassState& s) { return s.path_angle_rad + s.alpha_rad; }

}  // namespace gyropanel
