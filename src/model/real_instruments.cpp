// The `real` instrument mode: fixed-step dynamics of the instruments over a kinematic flight,
// with checkpoints for seeking (real_instruments.hpp). The models, in the order of a step:
//
// - Pilot actions (cage, uncage, set the heading indicator, set the Kollsman window) that fall
//   in (t_from, t_to] are applied first.
// - Roll-in: the aircraft's bank follows the flight's (the table's roll, or the coordinated
//   bank of its turn rate) at most at params.roll_rate_dps; the flight path, and so the turn
//   rate and every acceleration, stays the table's.
// - Specific force f = a - g from the flight path's acceleration (a_hor along the track,
//   v_hor * omega across it, a_vert up) in the local frame (north, east, down) and in body
//   axes (heading, pitch, the rolled-in bank, 3-2-1 Euler angles).
// - Ball: -(f_lateral / f_normal) / full-scale ratio, first-order lag (FG slip_skid_ball).
// - Turn coordinator (electric): needle = gyro factor x (turn rate + 0.15 x roll rate),
//   first-order lag, stop at 2.5 standard rates; gyro factor 1 - (1 - spin)^3 (FG
//   turn_indicator). Its OFF flag shows whenever the electrical system has failed.
// - Engine: shaft power required = (D V + m g v_vert + m V dV/dt) / eta_prop with
//   D = q S (CD0 + k CL^2) (+ rolling friction on the part of the weight the wing does not
//   carry); the engine gives that power between idle and the power available
//   (Gagg-Ferrar), fuel flow = BSFC x power; RPM from the propeller's power absorption
//   (real_instrument_params.hpp), first-order lag. Dry tanks: the engine stops (power 0,
//   the propeller windmills), at the time found within the step.
// - Vacuum gyros (attitude and heading indicators): spin follows the pump (full from idle
//   RPM, proportional below; nothing after a vacuum failure) by FG gyro.cxx's rates.
// - Attitude indicator: indicated = true attitude + error (+ FG's under-spin error). The
//   erection system drives the error toward that of the apparent vertical (-f) at most
//   ai_erection_rate_dpm (x spin x suction): in a coordinated turn toward wings level, under
//   acceleration toward nose up, in straight steady flight back to true. Crossing the bank or
//   pitch limit (on the aircraft's attitude) tumbles it: the gyro topples by the tumble kicks
//   and re-erects at ai_tumbled_erection_rate_dpm until it is within 2 deg of erect. Caged it
//   reads 0/0; uncaged it starts erect to the aircraft's attitude of that moment.
// - Heading indicator: indicated = magnetic heading + error, set to the compass at t = 0.
//   The error drifts at -15.04 deg/h x sin(latitude) (the Earth's rate as seen by an
//   uncorrected gyro: in the northern hemisphere the reading decreases) plus the mechanical
//   drift; a spun-down gyro wanders and, below hi_stick_spin, is dragged round with the case.
// - Magnetic compass: the card hangs along the apparent gravity -f and its magnet points
//   along the Earth's field projected onto the card's plane; the target reading is the angle,
//   in that plane, from the projected field to the projected nose. This one model gives the
//   northerly turning error (the card banks with the aircraft in a coordinated turn; FG's
//   Williams formula is its steady-turn case) and the acceleration error (ANDS) with the
//   right signs in both hemispheres. The card swings to it as a damped second-order system.
// - VSI: the case's pressure altitude lags the static port's with time constant vsi_lag_s
//   (integrated exactly for an input linear over the step); the needle shows
//   (H_static - H_case) / tau, so a steady climb reads its rate after a first-order rise
//   (63 % at tau). Pressure altitude, not pressure, so the needle reads the rate of change of
//   standard-setting indicated altitude and does not move when the Kollsman knob turns.
// Outputs read the pitot-static system at t: static and total pressure (each frozen at the
// value of its failure time when that port is blocked), IAS = CAS of their difference,
// altimeter = pressure altitude against the Kollsman window, OAT = static temperature plus
// the ram rise.
#include "gyropanel/model/real_instruments.hpp"

#include <algorithm>
#include <cmath>

#include "gyropanel/model/angles.hpp"
#include "gyropanel/model/instruments.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel {
namespace {

using detail::RealDynState;

constexpr double kG = isa::kG0_mps2;
constexpr double kEarthRate_dph = 15.041067;  // 360 deg per sidereal day (23.934 h)
constexpr double kInf = std::numeric_limits<double>::infinity();

// First-order lag over dt: x -> u with time constant tau (exact for a constant u).
void lag(double& x, double u, double dt, double tau) {
  if (tau <= 0.0) {
    x = u;
    return;
  }
  x += (u - x) * -std::expm1(-dt / tau);
}

void spin_toward(double& spin, double power, double dt, const RealInstrumentParams& p) {
  if (spin < power) spin = std::min(power, spin + p.gyro_spin_up_per_s * power * dt);
  else spin = std::max(power, spin - p.gyro_spin_down_per_s * dt);
}

// Body axes and the specific force in the local (north, east, down) frame and in body axes.
struct Frames {
  Vec3 f_ned;   // specific force a - g
  Vec3 f_body;  // x forward, y right wing, z down
  Vec3 x_body;  // the nose, in the local frame
};

}  // namespace

struct RealInstruments::Inputs {
  double t_s = 0.0;
  FlightState fs;
  double a_hor_mps2 = 0.0, a_vert_mps2 = 0.0;
  IsaState air;  // of the day, at the aircraft
  FailureMask failures = 0;
};

namespace {

Frames frames_of(double heading_deg, double pitch_deg, double bank_deg, double v_hor_mps,
                 double turn_rate_dps, double a_hor, double a_vert) {
  const double psi = units::deg_to_rad(heading_deg);
  const double th = units::deg_to_rad(pitch_deg);
  const double ph = units::deg_to_rad(bank_deg);
  const double cps = std::cos(psi), sps = std::sin(psi);
  const double cth = std::cos(th), sth = std::sin(th);
  const double cph = std::cos(ph), sph = std::sin(ph);
  const Vec3 along{cps, sps, 0.0};
  const Vec3 right{-sps, cps, 0.0};
  const double omega = units::deg_to_rad(turn_rate_dps);
  const Vec3 a = a_hor * along + (v_hor_mps * omega) * right + Vec3{0.0, 0.0, -a_vert};
  Frames f;
  f.f_ned = a - Vec3{0.0, 0.0, kG};
  const Vec3 xb{cth * cps, cth * sps, -sth};
  const Vec3 yb{sph * sth * cps - cph * sps, sph * sth * sps + cph * cps, sph * cth};
  const Vec3 zb{cph * sth * cps + sph * sps, cph * sth * sps - sph * cps, cph * cth};
  f.f_body = {dot(xb, f.f_ned), dot(yb, f.f_ned), dot(zb, f.f_ned)};
  f.x_body = xb;
  return f;
}

// The compass card's target reading (deg): the card's plane is normal to the apparent gravity.
double compass_target_deg(const Frames& fr, double variation_deg, double dip_deg) {
  const double fn = norm(fr.f_ned);
  const Vec3 down = fn > 1e-9 ? (-1.0 / fn) * fr.f_ned : Vec3{0.0, 0.0, 1.0};
  const double mu = units::deg_to_rad(dip_deg), dec = units::deg_to_rad(variation_deg);
  const Vec3 b{std::cos(mu) * std::cos(dec), std::cos(mu) * std::sin(dec), std::sin(mu)};
  const Vec3 m = b - dot(b, down) * down;
  const Vec3 n = fr.x_body - dot(fr.x_body, down) * down;
  return wrap_360(units::rad_to_deg(std::atan2(dot(cross(m, n), down), dot(m, n))));
}

double ball_target(const Frames& fr, double full_scale_ratio) {
  const double lateral = fr.f_body.y, normal = -fr.f_body.z;
  if (normal > 0.0) return std::clamp(-(lateral / normal) / full_scale_ratio, -1.0, 1.0);
  if (lateral != 0.0) return lateral > 0.0 ? -1.0 : 1.0;
  return 0.0;
}

}  // namespace

const char* instrument_mode_name(InstrumentMode mode) { return mode == InstrumentMode::Ideal ? "ideal" : "real"; }

std::optional<InstrumentMode> parse_instrument_mode(std::string_view name) {
  if (name == "ideal") return InstrumentMode::Ideal;
  if (name == "real") return InstrumentMode::Real;
  return std::nullopt;
}

RealInstruments::RealInstruments(std::shared_ptr<const Trajectory> trajectory, FlightEnvironment environment,
                                 RealInstrumentParams params, InstrumentMode mode, std::vector<PilotAction> actions)
    : trajectory_(std::move(trajectory)),
      env_(std::move(environment)),
      params_(params),
      mode_(mode),
      day_(env_.qnh_hpa, env_.isa_dev_c) {
  if (!(params_.step_s > 0.0)) params_.step_s = 0.05;
  // Every step of the whole flight is taken here; past the limit that would be minutes.
  if (mode_ == InstrumentMode::Real && trajectory_->duration_s() > kMaxRealInstrumentsFlightS) {
    mode_ = InstrumentMode::Ideal;
    fell_back_to_ideal_ = true;
  }
  variation_deg_ = effective_variation_deg(env_);
  dip_deg_ = effective_dip_deg(env_);

  // Propeller: P = K sigma (n^3 - b V n^2), n in rev/s. Full power at rest turns n_s; full
  // power at V_m turns n_m (the profile's rpm_max).
  const AircraftProfile& prof = trajectory_->profile();
  const double n_s = params_.static_rpm_full_power / 60.0;
  const double n_m = prof.rpm_max / 60.0;
  const double p_max_w = params_.max_power_kw * 1000.0;
  prop_k_ = n_s > 0.0 ? p_max_w / (n_s * n_s * n_s) : 1.0;
  const double v_m = units::kt_to_mps(params_.full_power_rpm_max_speed_kt);
  prop_b_ = (v_m > 0.0 && n_m > 0.0) ? std::max(0.0, (n_m - n_s * n_s * n_s / (n_m * n_m)) / v_m) : 0.0;
  const double n_idle = prof.rpm_idle / 60.0;
  idle_power_w_ = prop_k_ * n_idle * n_idle * n_idle;
  initial_fuel_kg_ = prof.total_initial_fuel_kg();

  // The blocked ports trap the pressures of their failure's time.
  static_fail_s_ = pitot_fail_s_ = kInf;
  for (const Failure& f : env_.failures) {
    if (f.kind == FailureKind::Static) static_fail_s_ = std::min(static_fail_s_, f.from_s);
    if (f.kind == FailureKind::Pitot) pitot_fail_s_ = std::min(pitot_fail_s_, f.from_s);
  }
  if (std::isfinite(static_fail_s_)) frozen_static_pa_ = inputs_at(static_fail_s_).air.pressure_pa;
  if (std::isfinite(pitot_fail_s_)) {
    const Inputs in = inputs_at(pitot_fail_s_);
    frozen_total_pa_ = in.air.pressure_pa +
                       air::impact_pressure_pa(in.fs.tas_mps, in.air.pressure_pa, in.air.temperature_k);
  }

  checkpoint_steps_ = std::max<long long>(1, std::llround(params_.checkpoint_interval_s / params_.step_s));
  total_steps_ = std::max<long long>(0, (long long)std::ceil(trajectory_->duration_s() / params_.step_s));
  for (const PilotAction& a : actions)
    if (std::isfinite(a.t_s)) actions_.push_back(a);
  std::stable_sort(actions_.begin(), actions_.end(),
                   [](const PilotAction& a, const PilotAction& b) { return a.t_s < b.t_s; });
  cursor_.k = -1;
  if (mode_ == InstrumentMode::Real) build_checkpoints(0);
}

RealInstruments::Inputs RealInstruments::inputs_at(double t_s) const {
  Inputs in;
  in.t_s = std::clamp(t_s, 0.0, trajectory_->duration_s());
  in.fs = trajectory_->state_at(in.t_s);
  const ProfilePoint pp = profile_at(trajectory_->plan(), in.t_s);
  in.a_hor_mps2 = pp.a_hor_mps2;
  in.a_vert_mps2 = pp.a_vert_mps2;
  in.air = day_.at_geometric(env_.field_elevation_m + in.fs.position.z);
  in.failures = active_failures(env_, t_s);
  return in;
}

double RealInstruments::measured_static_pa(const Inputs& in) const {
  return in.t_s >= static_fail_s_ ? frozen_static_pa_ : in.air.pressure_pa;
}

double RealInstruments::measured_total_pa(const Inputs& in) const {
  if (in.t_s >= pitot_fail_s_) return frozen_total_pa_;
  return in.air.pressure_pa + air::impact_pressure_pa(in.fs.tas_mps, in.air.pressure_pa, in.air.temperature_k);
}

namespace {

// Propeller speed (rev/s) absorbing shaft power p_w at airspeed v: the root n >= b v of
// n^3 - b v n^2 = p / (K sigma). Newton from above converges monotonically (the cubic is
// convex there); a fixed number of iterations keeps it the same on every path.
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

}  // namespace

RealDynState RealInstruments::initial_state() const {
  const RealInstrumentParams& p = params_;
  const Inputs in = inputs_at(0.0);
  RealDynState s;
  s.k = 0;
  s.kollsman_hpa = effective_kollsman_hpa(env_);
  s.bank_deg = in.fs.roll_deg;
  const Frames fr = frames_of(in.fs.heading_deg, in.fs.pitch_deg, s.bank_deg, in.fs.v_hor_mps, in.fs.turn_rate_dps,
                              in.a_hor_mps2, in.a_vert_mps2);
  s.ball = ball_target(fr, p.ball_full_scale_ratio);
  s.needle_dps = in.fs.turn_rate_dps;
  s.ai_beyond_limits = std::abs(wrap_180(s.bank_deg)) > p.ai_bank_limit_deg || std::abs(in.fs.pitch_deg) > p.ai_pitch_limit_deg;
  // Before the flight the compass has settled on the aircraft at rest and the heading
  // indicator was set to it.
  const Frames at_rest = frames_of(in.fs.heading_deg, in.fs.pitch_deg, s.bank_deg, 0.0, 0.0, 0.0, 0.0);
  s.card_deg = compass_target_deg(at_rest, variation_deg_, dip_deg_);
  s.hi_err_deg = wrap_180(s.card_deg - (in.fs.heading_deg - variation_deg_));
  s.vsi_case_alt_m = s.vsi_static_alt_m = air::standard_pressure_altitude_m(measured_static_pa(in));
  apply_actions(s, 0.0, in.fs.pitch_deg, in.fs.heading_deg - variation_deg_);
  s.fuel_kg = initial_fuel_kg_;
  if (!trajectory_->profile().tanks.empty() && initial_fuel_kg_ <= 0.0) {
    s.engine_stopped = true;
    s.exhausted_at_s = 0.0;
  }
  // Engine: the equilibrium of its first instant (a zero-length step).
  RealDynState probe = s;
  long long unused = 0;
  probe.rpm = 0.0;
  step(probe, 0.0, 0.0, unused);
  s.power_w = probe.power_w;
  s.flow_kgph = probe.flow_kgph;
  s.rpm = 60.0 * prop_speed_rps(s.power_w, in.fs.tas_mps, in.air.density_kgm3 / isa::kRho0_kgm3, prop_k_, prop_b_);
  return s;
}

// Pilot actions at or before t_s not yet applied, in time order.
void RealInstruments::apply_actions(RealDynState& s, double t_s, double pitch_deg, double magnetic_heading_deg) const {
  while (s.next_action < actions_.size() && actions_[s.next_action].t_s <= t_s) {
    const PilotAction& a = actions_[s.next_action++];
    switch (a.kind) {
      case PilotAction::Kind::CageAttitude:
        s.ai_caged = true;
        s.ai_tumbled = false;
        break;
      case PilotAction::Kind::UncageAttitude:
        if (s.ai_caged) {
          s.ai_caged = false;
          s.ai_err_roll_deg = wrap_180(-s.bank_deg);
          s.ai_err_pitch_deg = -pitch_deg;
        }
        break;
      case PilotAction::Kind::SetHeadingIndicator:
        s.hi_err_deg = wrap_180((std::isnan(a.value) ? s.card_deg : a.value) - magnetic_heading_deg);
        break;
      case PilotAction::Kind::SetKollsman:
        if (std::isfinite(a.value)) s.kollsman_hpa = a.value;
        break;
    }
  }
}

void RealInstruments::step(RealDynState& s, double t_from, double t_to, long long& steps) const {
  ++steps;
  const RealInstrumentParams& p = params_;
  const double dt = std::max(0.0, t_to - t_from);
  const Inputs in = inputs_at(t_to);
  const double pitch = in.fs.pitch_deg;
  const double mag_heading = in.fs.heading_deg - variation_deg_;

  apply_actions(s, t_to, pitch, mag_heading);

  // Roll-in at a finite rate.
  const double old_bank = s.bank_deg;
  const double max_roll = p.roll_rate_dps * dt;
  s.bank_deg += std::clamp(in.fs.roll_deg - s.bank_deg, -max_roll, max_roll);
  if (dt > 0.0) s.roll_rate_dps = (s.bank_deg - old_bank) / dt;

  const Frames fr = frames_of(in.fs.heading_deg, pitch, s.bank_deg, in.fs.v_hor_mps, in.fs.turn_rate_dps,
                              in.a_hor_mps2, in.a_vert_mps2);

  // Ball.
  lag(s.ball, ball_target(fr, p.ball_full_scale_ratio), dt, p.ball_lag_s);

  // Turn coordinator (electric).
  spin_toward(s.tc_spin, (in.failures & failure_bit(FailureKind::Electrical)) ? 0.0 : 1.0, dt, p);
  const double lost = 1.0 - s.tc_spin;
  const double gyro_factor = 1.0 - lost * lost * lost;
  lag(s.needle_dps, gyro_factor * (in.fs.turn_rate_dps + p.turn_roll_rate_gain * s.roll_rate_dps), dt, p.turn_lag_s);

  // Engine and fuel.
  {
    const double v = in.fs.tas_mps;
    const double rho = in.air.density_kgm3;
    const double sigma = rho / isa::kRho0_kgm3;
    const double qs = 0.5 * rho * v * v * p.wing_area_m2;
    const double lift = p.mass_kg * -fr.f_body.z;  // the floor-normal force the flight needs
    double drag = 0.0;
    if (qs > 0.0) {
      const double cl = lift / qs;
      const double cl_wing = std::clamp(cl, -p.cl_max, p.cl_max);
      const double on_wheels = std::max(0.0, lift - p.cl_max * qs);
      drag = qs * (p.cd0 + p.induced_drag_k * cl_wing * cl_wing) + p.rolling_friction * on_wheels;
    }
    const double climb_w = p.mass_kg * kG * in.fs.v_vert_mps;
    const double accel_w = p.mass_kg * (in.fs.v_hor_mps * in.a_hor_mps2 + in.fs.v_vert_mps * in.a_vert_mps2);
    const double required_w = (drag * v + climb_w + accel_w) / p.prop_efficiency;
    const double available_w = p.max_power_kw * 1000.0 * std::max(0.0, 1.132 * sigma - 0.132);
    double power_w = s.engine_stopped ? 0.0 : std::clamp(required_w, idle_power_w_, std::max(idle_power_w_, available_w));
    double flow = p.bsfc_kg_per_kwh * power_w / 1000.0;
    const bool has_tanks = !trajectory_->profile().tanks.empty();
    if (!s.engine_stopped && has_tanks) {
      const double burn = flow / units::kSecondsPerHour * dt;
      if (burn >= s.fuel_kg && flow > 0.0 && dt > 0.0) {
        s.exhausted_at_s = t_from + s.fuel_kg / (flow / units::kSecondsPerHour);
        s.fuel_kg = 0.0;
        s.engine_stopped = true;
      } else {
        s.fuel_kg -= burn;
      }
    }
    if (s.engine_stopped) power_w = flow = 0.0;
    s.power_w = power_w;
    s.flow_kgph = flow;
    lag(s.rpm, 60.0 * prop_speed_rps(power_w, v, sigma, prop_k_, prop_b_), dt, p.rpm_lag_s);
  }

  // Vacuum gyros.
  const double suction = (in.failures & failure_bit(FailureKind::Vacuum))
                             ? 0.0
                             : std::clamp(s.rpm / p.vacuum_full_suction_rpm, 0.0, 1.0);
  spin_toward(s.ai_spin, suction, dt, p);
  spin_toward(s.hi_spin, suction, dt, p);

  // Attitude indicator.
  const bool beyond = std::abs(wrap_180(s.bank_deg)) > p.ai_bank_limit_deg || std::abs(pitch) > p.ai_pitch_limit_deg;
  if (s.ai_caged) {
    s.ai_err_roll_deg = s.ai_err_pitch_deg = 0.0;
  } else {
    if (beyond && !s.ai_beyond_limits) {
      s.ai_tumbled = true;
      s.ai_err_roll_deg = wrap_180(s.ai_err_roll_deg + (s.bank_deg >= 0.0 ? 1.0 : -1.0) * p.ai_tumble_roll_kick_deg);
      s.ai_err_pitch_deg += (pitch >= 0.0 ? 1.0 : -1.0) * p.ai_tumble_pitch_kick_deg;
    }
    // The apparent vertical, as the attitude it would give.
    const Vec3 g_app = -1.0 * fr.f_body;
    const double app_roll = units::rad_to_deg(std::atan2(g_app.y, g_app.z));
    const double app_pitch = units::rad_to_deg(std::atan2(-g_app.x, std::hypot(g_app.y, g_app.z)));
    const double d_roll = wrap_180(wrap_180(app_roll - s.bank_deg) - s.ai_err_roll_deg);
    const double d_pitch = (app_pitch - pitch) - s.ai_err_pitch_deg;
    const double rate_dps = (s.ai_tumbled ? p.ai_tumbled_erection_rate_dpm : p.ai_erection_rate_dpm) / 60.0 *
                            std::min(s.ai_spin, suction);
    const auto erect = [&](double d) { return std::clamp(d / p.ai_erection_tau_s, -rate_dps, rate_dps) * dt; };
    s.ai_err_roll_deg = wrap_180(s.ai_err_roll_deg + erect(d_roll));
    s.ai_err_pitch_deg += erect(d_pitch);
    if (s.ai_tumbled && std::abs(d_roll) < 2.0 && std::abs(d_pitch) < 2.0) s.ai_tumbled = false;
  }
  s.ai_beyond_limits = beyond;

  // Heading indicator.
  {
    const double lat = units::deg_to_rad(env_.origin_lat_deg);
    const double drift_dps = (-kEarthRate_dph * std::sin(lat) + p.hi_mechanical_drift_dph) / units::kSecondsPerHour +
                             p.hi_underspin_wander_dpm / units::kSecondsPerMinute * (1.0 - s.hi_spin);
    const double dragged = s.hi_spin < p.hi_stick_spin ? (p.hi_stick_spin - s.hi_spin) / p.hi_stick_spin : 0.0;
    s.hi_err_deg = wrap_180(s.hi_err_deg + (drift_dps - dragged * in.fs.turn_rate_dps) * dt);
  }

  // Magnetic compass card: c'' + 2 zeta wn c' + wn^2 c = wn^2 target (semi-implicit Euler).
  {
    const double wn = 2.0 * units::kPi / p.compass_period_s;
    const double e = wrap_180(compass_target_deg(fr, variation_deg_, dip_deg_) - s.card_deg);
    s.card_rate_dps += (wn * wn * e - 2.0 * p.compass_damping * wn * s.card_rate_dps) * dt;
    s.card_deg = wrap_360(s.card_deg + s.card_rate_dps * dt);
  }

  // VSI case: the lag integrated exactly for a static pressure altitude that changes linearly
  // over the step (a first-order hold), so a steady climb reads its rate without a bias from
  // the step size.
  {
    const double u0 = s.vsi_static_alt_m, u1 = air::standard_pressure_altitude_m(measured_static_pa(in));
    if (dt > 0.0 && p.vsi_lag_s > 0.0) {
      const double h = dt / p.vsi_lag_s;
      const double one_minus_a = -std::expm1(-h);
      const double ramp = h < 1e-4 ? h / 2.0 - h * h / 6.0 : 1.0 - one_minus_a / h;
      s.vsi_case_alt_m = (1.0 - one_minus_a) * s.vsi_case_alt_m + one_minus_a * u0 + (u1 - u0) * ramp;
    } else if (p.vsi_lag_s <= 0.0) {
      s.vsi_case_alt_m = u1;
    }
    s.vsi_static_alt_m = u1;
  }
}

void RealInstruments::advance(RealDynState& s, long long k, long long& steps) const {
  while (s.k < k) {
    step(s, step_time(s.k), step_time(s.k + 1), steps);
    ++s.k;
  }
}

void RealInstruments::build_checkpoints(std::size_t from_index) {
  if (checkpoints_.empty() || from_index == 0) {
    checkpoints_.assign(1, initial_state());
  } else {
    checkpoints_.resize(std::min(from_index, checkpoints_.size() - 1) + 1);
  }
  RealDynState s = checkpoints_.back();
  long long unused = 0;
  while (s.k < total_steps_) {
    const long long next = std::min(total_steps_, (s.k / checkpoint_steps_ + 1) * checkpoint_steps_);
    advance(s, next, unused);
    if (s.k % checkpoint_steps_ == 0) checkpoints_.push_back(s);
  }
  exhausted_at_s_.reset();
  if (s.engine_stopped && s.exhausted_at_s <= trajectory_->duration_s()) exhausted_at_s_ = s.exhausted_at_s;
  cursor_ = RealDynState{};
  cursor_.k = -1;
}

void RealInstruments::set_pilot_actions(std::vector<PilotAction> actions) {
  std::vector<PilotAction> sorted;
  for (const PilotAction& a : actions)
    if (std::isfinite(a.t_s)) sorted.push_back(a);
  std::stable_sort(sorted.begin(), sorted.end(), [](const PilotAction& a, const PilotAction& b) { return a.t_s < b.t_s; });
  const auto same = [](const PilotAction& a, const PilotAction& b) {
    return a.t_s == b.t_s && a.kind == b.kind &&
           (a.value == b.value || (std::isnan(a.value) && std::isnan(b.value)));
  };
  std::size_t i = 0;
  while (i < sorted.size() && i < actions_.size() && same(sorted[i], actions_[i])) ++i;
  if (i == sorted.size() && i == actions_.size()) return;
  double t_change = kInf;
  if (i < sorted.size()) t_change = std::min(t_change, sorted[i].t_s);
  if (i < actions_.size()) t_change = std::min(t_change, actions_[i].t_s);
  actions_ = std::move(sorted);
  if (mode_ != InstrumentMode::Real) return;
  // The last checkpoint strictly before the change has applied only actions before it.
  const double interval_s = double(checkpoint_steps_) * params_.step_s;
  const double j = std::ceil(t_change / interval_s) - 1.0;
  build_checkpoints(j <= 0.0 ? 0 : std::size_t(j));
}

RealReadings RealInstruments::query(RealDynState& cursor, double t_s, long long& steps) const {
  const double t = std::clamp(std::isfinite(t_s) ? t_s : 0.0, 0.0, trajectory_->duration_s());
  const long long k = std::clamp<long long>((long long)std::floor(t / params_.step_s), 0, total_steps_);
  const long long c = k / checkpoint_steps_;
  if (!(cursor.k >= c * checkpoint_steps_ && cursor.k <= k)) cursor = checkpoints_[std::size_t(c)];
  advance(cursor, k, steps);
  const double tk = step_time(k);
  if (t > tk) {
    RealDynState partial = cursor;
    step(partial, tk, t, steps);
    return output(partial, t);
  }
  return output(cursor, t);
}

RealReadings RealInstruments::readings_at(double t_s) {
  last_query_steps_ = 0;
  if (mode_ == InstrumentMode::Ideal) return ideal_readings(*trajectory_, env_, t_s);
  return query(cursor_, t_s, last_query_steps_);
}

RealReadings RealInstruments::evaluate_at(double t_s) const {
  if (mode_ == InstrumentMode::Ideal) return ideal_readings(*trajectory_, env_, t_s);
  RealDynState cursor;
  cursor.k = -1;
  long long steps = 0;
  return query(cursor, t_s, steps);
}

RealReadings RealInstruments::output(const RealDynState& s, double t_s) const {
  const RealInstrumentParams& p = params_;
  const Inputs in = inputs_at(t_s);
  RealReadings r;
  r.t_s = in.t_s;
  r.maneuver = in.fs.maneuver;

  const double ps = measured_static_pa(in);
  const double pt = measured_total_pa(in);
  r.ias_kt = units::mps_to_kt(air::cas_from_impact_pressure_mps(pt - ps));
  r.tas_kt = units::mps_to_kt(in.fs.tas_mps);
  r.kollsman_hpa = s.kollsman_hpa;
  r.altimeter_ft = units::m_to_ft(air::altimeter_indicated_m(ps, s.kollsman_hpa));
  r.vsi_ind_fpm = units::mps_to_fpm((air::standard_pressure_altitude_m(ps) - s.vsi_case_alt_m) / p.vsi_lag_s);

  r.compass_ind_deg = wrap_360(s.card_deg);
  r.heading_ind_deg = wrap_360(in.fs.heading_deg - variation_deg_ + s.hi_err_deg);

  if (s.ai_caged) {
    r.ai_roll_deg = 0.0;
    r.ai_pitch_deg = 0.0;
  } else {
    double under = 0.0;
    if (s.ai_spin < p.ai_underspin_spin && p.ai_underspin_spin > 0.0) {
      const double x = (p.ai_underspin_spin - s.ai_spin) / p.ai_underspin_spin;
      under = x * x;
    }
    r.ai_roll_deg = -wrap_180(-(s.bank_deg + s.ai_err_roll_deg + under * p.ai_underspin_roll_deg));  // (-180, 180]
    r.ai_pitch_deg = std::clamp(in.fs.pitch_deg + s.ai_err_pitch_deg + under * p.ai_underspin_pitch_deg, -90.0, 90.0);
  }
  r.turn_ind_dps = std::clamp(s.needle_dps, -p.turn_needle_stop_dps, p.turn_needle_stop_dps);
  r.ball_ind = s.ball;
  r.mach = in.air.speed_of_sound_mps > 0.0 ? in.fs.tas_mps / in.air.speed_of_sound_mps : 0.0;
  r.oat_ind_c = units::kelvin_to_celsius(air::ram_temperature_k(in.air.temperature_k, r.mach, p.oat_recovery_factor));

  r.rpm_ind = s.rpm;
  r.fuel_flow_kgph = s.flow_kgph;
  r.fuel_ind_kg = s.fuel_kg;
  const AircraftProfile& prof = trajectory_->profile();
  r.tank_count = std::min<int>(int(prof.tanks.size()), kMaxTanks);
  for (int i = 0; i < r.tank_count; ++i)
    r.tank_fuel_kg[std::size_t(i)] =
        initial_fuel_kg_ > 0.0 ? prof.tanks[std::size_t(i)].initial_kg * (s.fuel_kg / initial_fuel_kg_) : 0.0;

  r.failures = in.failures;
  r.engine_stopped = s.engine_stopped;
  r.fuel_exhausted_at_s = s.exhausted_at_s;
  r.ai_tumbled = s.ai_tumbled;
  r.ai_caged = s.ai_caged;
  r.turn_off_flag = (in.failures & failure_bit(FailureKind::Electrical)) != 0;

  r.bank_deg = s.bank_deg;
  r.static_pressure_hpa = units::pa_to_hpa(in.air.pressure_pa);
  r.engine_power_kw = s.power_w / 1000.0;
  r.ai_spin = s.ai_spin;
  r.hi_spin = s.hi_spin;
  r.tc_spin = s.tc_spin;
  return r;
}

}  // namespace gyropanel
