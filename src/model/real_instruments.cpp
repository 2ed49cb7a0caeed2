// The `real` instrument mode: fixed-step dynamics of the instruments over a kinematic flight,
// with checkpoints for seeking (real_instruments.hpp). Each instrument is a model of its own
// in instrument_models/ (a state, a step over plain inputs, a read); a step here takes the
// flight's inputs at its end and runs them (step_instruments in instrument_step.cpp, the step the
// fly mode's live_instruments.cpp takes too) in this order:
//
// - Pilot actions (cage, uncage, set the heading indicator, set the Kollsman window) that fall
//   in (t_from, t_to] are applied first.
// - Roll-in (roll_in.hpp): the aircraft's bank follows the flight's at a finite rate; the
//   flight path, and so the turn rate and every acceleration, stays the table's.
// - Frames (frames.hpp): the specific force of the flight path in the local frame and in body
//   axes (heading, pitch, the rolled-in bank).
// - Ball (slip_ball.hpp) and turn coordinator (turn_coordinator.hpp, electric: its OFF flag
//   shows whenever the electrical system has failed).
// - Engine and fuel (engine.hpp), then the vacuum pump it drives (vacuum.hpp), then the vacuum
//   gyros: attitude (attitude_gyro.hpp) and heading (heading_gyro.hpp) indicators.
// - Magnetic compass (magnetic_compass.hpp) and VSI (vsi.hpp).
// Outputs read the pitot-static system at t (pitot_static.hpp) and every model's state.
#include "gyropanel/model/real_instruments.hpp"

#include <algorithm>
#include <cmath>

#include "gyropanel/model/angles.hpp"
#include "gyropanel/model/atmosphere.hpp"
#include "gyropanel/model/instrument_models/frames.hpp"
#include "gyropanel/model/instrument_step.hpp"
#include "gyropanel/model/instruments.hpp"
#include "gyropanel/model/magnetic_field.hpp"
#include "gyropanel/model/turbulence.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel {

using namespace instrument_models;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

using Inputs = FlightInputs;

// The take-off roll: a maneuver that starts below the stall speed (the wheels carry the
// aircraft) and speeds up at the field's level (within a centimetre), neither climbing nor
// descending. A pilot opens the throttle fully for it.
bool take_off_roll(const Inputs& in, const Trajectory& trajectory, const RealInstrumentParams& p) {
  if (!(std::abs(in.fs.position.z) < 0.01 && std::abs(in.fs.v_vert_mps) < 1e-9 && in.a_hor_mps2 > 0.0)) return false;
  const double start_mps = trajectory.state_at(trajectory.start_time_s(in.fs.maneuver)).v_hor_mps;
  const double stall_mps =
      std::sqrt(2.0 * p.mass_kg * isa::kG0_mps2 / (in.air.density_kgm3 * p.wing_area_m2 * p.cl_max));
  return start_mps < stall_mps;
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
  // The field on the table's start date (else kDefaultMagneticDateUnixMs).
  const double year = magnetic_year(trajectory_->plan().settings.start_time_unix_ms);
  variation_deg_ = effective_variation_deg(env_, year);
  dip_deg_ = effective_dip_deg(env_, year);
  if (mode_ == InstrumentMode::Real) field_ = MagneticFieldAlongPath(*trajectory_, env_, wmm2025(), year);
  engine_ = engine_constants(params_, trajectory_->profile());
  const TurbulenceLevel level = parse_turbulence_level(env_.turbulence).value_or(TurbulenceLevel::None);
  if (mode_ == InstrumentMode::Real && level != TurbulenceLevel::None)
    gusts_ = GustResponseSeries(GustSeries(*trajectory_, level, std::uint64_t(env_.turbulence_seed), params_.step_s),
                                *trajectory_);

  // The blocked ports trap the pressures of their failure's time.
  ports_ = blocked_ports(env_);
  if (std::isfinite(ports_.static_fail_s)) ports_.frozen_static_pa = inputs_at(ports_.static_fail_s).air.pressure_pa;
  if (std::isfinite(ports_.pitot_fail_s))
    ports_.frozen_total_pa = total_pressure_pa(air_data(inputs_at(ports_.pitot_fail_s)));

  checkpoint_steps_ = std::max<long long>(1, std::llround(params_.checkpoint_interval_s / params_.step_s));
  total_steps_ = std::max<long long>(0, (long long)std::ceil(trajectory_->duration_s() / params_.step_s));
  for (const PilotAction& a : actions)
    if (std::isfinite(a.t_s)) actions_.push_back(a);
  std::stable_sort(actions_.begin(), actions_.end(),
                   [](const PilotAction& a, const PilotAction& b) { return a.t_s < b.t_s; });
  cursor_.k = -1;
  if (mode_ == InstrumentMode::Real) build_checkpoints(0);
}

double RealInstruments::variation_deg(double t_s) const {
  return mode_ == InstrumentMode::Real ? field_.variation_deg(t_s) : variation_deg_;
}
double RealInstruments::dip_deg(double t_s) const {
  return mode_ == InstrumentMode::Real ? field_.dip_deg(t_s) : dip_deg_;
}

RealInstruments::Inputs RealInstruments::inputs_at(double t_s) const {
  Inputs in;
  in.t_s = std::clamp(t_s, 0.0, trajectory_->duration_s());
  in.fs = trajectory_->state_at(in.t_s);
  const ProfilePoint pp = profile_at(trajectory_->plan(), in.t_s);
  in.a_hor_mps2 = pp.a_hor_mps2;
  in.a_vert_mps2 = pp.a_vert_mps2;
  in.gust = gusts_.at(in.t_s);
  // The gusts carry the aircraft up and down about the table's path (turbulence_response.hpp).
  const double height_m = gusts_.calm() ? in.fs.position.z : in.fs.position.z + in.gust.height_m;
  in.air = day_.at_geometric(env_.field_elevation_m + height_m);
  in.failures = active_failures(env_, t_s);
  in.variation_deg = field_.variation_deg(in.t_s);
  in.dip_deg = field_.dip_deg(in.t_s);
  in.take_off_roll = take_off_roll(in, *trajectory_, params_);
  return in;
}

RealInstruments::State RealInstruments::initial_state() const {
  const Inputs in = inputs_at(0.0);
  // Before the flight the compass has settled on the aircraft at rest and the heading
  // indicator was set to it. A roll that starts the flight has the throttle open from its first
  // instant, though a zero-length "lined up" row may hold that instant at rest.
  const Frames at_rest = frames_of({in.fs.heading_deg, in.fs.pitch_deg, in.fs.roll_deg, 0.0, 0.0, 0.0, 0.0});
  State s = start_instruments(constants(), in, at_rest, inputs_at(step_time(1)).take_off_roll);
  s.kollsman_hpa = effective_kollsman_hpa(env_);
  apply_actions(s, 0.0, in.fs.pitch_deg, in.fs.heading_deg - in.variation_deg);
  return s;
}

// Pilot actions at or before t_s not yet applied, in time order.
void RealInstruments::apply_actions(State& s, double t_s, double pitch_deg, double magnetic_heading_deg) const {
  while (s.next_action < actions_.size() && actions_[s.next_action].t_s <= t_s) {
    const PilotAction& a = actions_[s.next_action++];
    switch (a.kind) {
      case PilotAction::Kind::CageAttitude: attitude_gyro_cage(s.attitude); break;
      case PilotAction::Kind::UncageAttitude: attitude_gyro_uncage(s.attitude, s.roll_in.bank_deg, pitch_deg); break;
      case PilotAction::Kind::SetHeadingIndicator:
        heading_gyro_set(s.heading, std::isnan(a.value) ? s.compass.card_deg : a.value, magnetic_heading_deg);
        break;
      case PilotAction::Kind::SetKollsman:
        if (std::isfinite(a.value)) s.kollsman_hpa = a.value;
        break;
    }
  }
}

void RealInstruments::step(State& s, double t_from, double t_to, long long& steps) const {
  ++steps;
  const Inputs in = inputs_at(t_to);
  apply_actions(s, t_to, gusted_pitch_deg(in), in.fs.heading_deg - in.variation_deg);
  step_instruments(s, constants(), in, t_from, std::max(0.0, t_to - t_from));
}

void RealInstruments::advance(State& s, long long k, long long& steps) const {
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
  State s = checkpoints_.back();
  long long unused = 0;
  while (s.k < total_steps_) {
    const long long next = std::min(total_steps_, (s.k / checkpoint_steps_ + 1) * checkpoint_steps_);
    advance(s, next, unused);
    if (s.k % checkpoint_steps_ == 0) checkpoints_.push_back(s);
  }
  exhausted_at_s_.reset();
  const EngineState& engine = s.engine;
  if (engine.stopped && engine.exhausted_at_s <= trajectory_->duration_s()) exhausted_at_s_ = engine.exhausted_at_s;
  cursor_ = State{};
  cursor_.k = -1;
}

void RealInstruments::set_pilot_actions(std::vector<PilotAction> actions) {
  std::vector<PilotAction> sorted;
  for (const PilotAction& a : actions)
    if (std::isfinite(a.t_s)) sorted.push_back(a);
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const PilotAction& a, const PilotAction& b) { return a.t_s < b.t_s; });
  const auto same = [](const PilotAction& a, const PilotAction& b) {
    return a.t_s == b.t_s && a.kind == b.kind && (a.value == b.value || (std::isnan(a.value) && std::isnan(b.value)));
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

RealReadings RealInstruments::query(State& cursor, double t_s, long long& steps) const {
  const double t = std::clamp(std::isfinite(t_s) ? t_s : 0.0, 0.0, trajectory_->duration_s());
  const long long k = std::clamp<long long>((long long)std::floor(t / params_.step_s), 0, total_steps_);
  const long long c = k / checkpoint_steps_;
  if (!(cursor.k >= c * checkpoint_steps_ && cursor.k <= k)) cursor = checkpoints_[std::size_t(c)];
  advance(cursor, k, steps);
  const double tk = step_time(k);
  if (t > tk) {
    State partial = cursor;
    step(partial, tk, t, steps);
    return output(partial, t);
  }
  return output(cursor, t);
}

InstrumentState RealInstruments::state_after_step(long long k) const {
  const long long at = std::clamp<long long>(k, 0, total_steps_);
  State s = checkpoints_.empty() ? initial_state() : checkpoints_[std::size_t(at / checkpoint_steps_)];
  long long steps = 0;
  advance(s, at, steps);
  return s;
}

RealReadings RealInstruments::readings_at(double t_s) {
  last_query_steps_ = 0;
  if (mode_ == InstrumentMode::Ideal) return ideal_readings(*trajectory_, env_, t_s);
  return query(cursor_, t_s, last_query_steps_);
}

RealReadings RealInstruments::evaluate_at(double t_s) const {
  if (mode_ == InstrumentMode::Ideal) return ideal_readings(*trajectory_, env_, t_s);
  State cursor;
  cursor.k = -1;
  long long steps = 0;
  return query(cursor, t_s, steps);
}

RealReadings RealInstruments::output(const State& s, double t_s) const {
  return read_instruments(s, constants(), inputs_at(t_s));
}

instrument_models::InstrumentConstants RealInstruments::constants() const {
  return {params_, engine_, ports_, trajectory_->profile(), env_.origin_lat_deg};
}

}  // namespace gyropanel
