// The fly mode's flight (fly_session.hpp).
#include "gyropanel/session/fly_session.hpp"

#include <algorithm>
#include <cmath>

#include "gyropanel/model/atmosphere.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel::session {

namespace {

LiveInstruments live_instruments(const AircraftProfile& profile, const FlightEnvironment& env, double start_offset_s,
                                 PointMassState start,
                                 const std::optional<instrument_models::InstrumentState>& carried) {
  start.t_s = 0.0;
  if (carried) return LiveInstruments(profile, env, start_offset_s, start, *carried);
  return LiveInstruments(profile, env, start_offset_s, start);
}

}  // namespace

FlySession::FlySession(const AircraftProfile& profile, FlightSettings settings, const PointMassState& start,
                       double start_offset_s, double throttle,
                       const std::optional<instrument_models::InstrumentState>& carried)
    : profile_(profile),
      aircraft_(point_mass_aircraft(profile)),
      settings_(std::move(settings)),
      start_offset_s_(start_offset_s),
      state_(start),
      instruments_(live_instruments(profile, settings_.environment, start_offset_s, start, carried)) {
  steps_per_instrument_step_ = std::max(1LL, std::llround(instruments_.step_s() / kPointMassStepS));
  state_.t_s = 0.0;
  controls_.throttle = std::clamp(throttle, 0.0, 1.0);
  state_.throttle = controls_.throttle;
  flown_.samples.push_back(state_);
  schedule_.rows.push_back(ControlRow{0.0, controls_, 0});
}

void FlySession::press(FlyKey key) {
  FlyControls c = controls_;
  switch (key) {
    case FlyKey::AileronLeft: c.aileron -= kAileronKeyStep; break;
    case FlyKey::AileronRight: c.aileron += kAileronKeyStep; break;
    case FlyKey::ElevatorDown: c.elevator += kElevatorKeyStep; break;
    case FlyKey::ElevatorUp: c.elevator -= kElevatorKeyStep; break;
    case FlyKey::ThrottleUp: c.throttle += kThrottleKeyStep; break;
    case FlyKey::ThrottleDown: c.throttle -= kThrottleKeyStep; break;
    case FlyKey::Centre: c.aileron = c.elevator = 0.0; break;
  }
  // Steps of 0.05 and 0.01 kept on their grid (twenty presses are exactly full deflection).
  c.aileron = std::round(c.aileron / kAileronKeyStep) * kAileronKeyStep;
  c.elevator = std::round(c.elevator / kElevatorKeyStep) * kElevatorKeyStep;
  c.throttle = std::round(c.throttle / kThrottleKeyStep) * kThrottleKeyStep;
  set_controls(c);
}

void FlySession::set_controls(const FlyControls& c) {
  const FlyControls clamped{std::clamp(c.aileron, -1.0, 1.0), std::clamp(c.elevator, -1.0, 1.0),
                            std::clamp(c.throttle, 0.0, 1.0)};
  if (stopped_ || (clamped.aileron == controls_.aileron && clamped.elevator == controls_.elevator &&
                   clamped.throttle == controls_.throttle))
    return;
  controls_ = clamped;
  controls_changed();
}

// The change takes effect at the next step: the schedule's row is at that step's time (the
// last row replaced when nothing was flown since it).
void FlySession::controls_changed() {
  const double t_s = double(steps_) * kPointMassStepS;
  if (schedule_.rows.back().t_s == t_s)
    schedule_.rows.back().controls = controls_;
  else
    schedule_.rows.push_back(ControlRow{t_s, controls_, 0});
}

void FlySession::advance(double frame_s) {
  if (stopped_ || !(frame_s > 0.0)) return;
  unspent_s_ += std::min(frame_s, kMaxFlyFrameS);
  const long long steps_per_sample = std::llround(kFlownSampleS / kPointMassStepS);
  // Whole steps, counted with a little slack so that 0.25 s is 25 steps, not 24 and a rest.
  const long long due = (long long)std::floor(unspent_s_ / kPointMassStepS + 1e-9);
  unspent_s_ = std::max(0.0, unspent_s_ - double(due) * kPointMassStepS);
  for (long long i = 0; i < due; ++i) {
    point_mass_step(state_, aircraft_, controls_, settings_.environment.field_elevation_m);
    ++steps_;
    state_.t_s = double(steps_) * kPointMassStepS;
    if (steps_ % steps_per_instrument_step_ == 0) instruments_.step(state_);
    if (steps_ % steps_per_sample == 0) {
      flown_.samples.push_back(state_);
      if (state_.stalled) ++flown_.stalled_samples;
    }
  }
}

void FlySession::stop() {
  if (stopped_) return;
  stopped_ = true;
  const long long steps_per_sample = std::llround(kFlownSampleS / kPointMassStepS);
  if (steps_ % steps_per_sample != 0) {
    flown_.samples.push_back(state_);
    if (state_.stalled) ++flown_.stalled_samples;
  }
  const double t_s = flight_time_s();
  if (t_s == 0.0) return;                                           // nothing flown: the schedule stays one row
  if (schedule_.rows.back().t_s == t_s) schedule_.rows.pop_back();  // a change nothing flew with
  schedule_.rows.push_back(ControlRow{t_s, controls_, 0});
}

FlySession fly_from_replay(const Trajectory& trajectory, const FlightSettings& settings, double t_s,
                           const RealInstruments* replay_instruments) {
  std::optional<instrument_models::InstrumentState> carried;
  const RealInstruments* r = replay_instruments;
  if (r && r->mode() == InstrumentMode::Real && !r->fell_back_to_ideal() && r->params().step_s > 0.0) {
    const long long k = (long long)std::floor(std::max(0.0, t_s) / r->params().step_s + 1e-9);
    carried = r->state_after_step(k);
    t_s = double(k) * r->params().step_s;
  }
  const FlightState f = trajectory.state_at(t_s);
  const PointMassAircraft a = point_mass_aircraft(trajectory.profile());
  const double field_m = settings.environment.field_elevation_m;
  const double path_rad = std::atan2(f.v_vert_mps, f.v_hor_mps);
  // The throttle that holds the speed on that path: T = D + m g sin(gamma), within 0 .. 1.
  const double rho = point_mass_density_kgm3(field_m, f.position.z);
  const double needed_n =
      point_mass_drag_n(a, f.tas_mps, rho, std::cos(path_rad)) + a.mass_kg * isa::kG0_mps2 * std::sin(path_rad);
  const double throttle = point_mass_throttle_for_thrust(a, needed_n, f.tas_mps, rho);
  const PointMassState start = point_mass_state(a, f.position, f.tas_mps, path_rad, units::deg_to_rad(f.heading_deg),
                                                units::deg_to_rad(f.roll_deg), throttle, field_m);
  return FlySession(trajectory.profile(), settings, start, f.t_s, throttle, carried);
}

}  // namespace gyropanel::session
