// The real instruments on a flight being flown (live_instruments.hpp): the replay's step
// (instrument_step.cpp) over inputs made from the point-mass aircraft's states.
#include "gyropanel/model/live_instruments.hpp"

#include <algorithm>
#include <cmath>

#include "gyropanel/model/instrument_models/frames.hpp"
#include "gyropanel/model/magnetic_field.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel {

using namespace instrument_models;
using Inputs = FlightInputs;

LiveInstruments::LiveInstruments(const AircraftProfile& profile, FlightEnvironment environment, double start_offset_s,
                                 const PointMassState& start)
    : profile_(profile),
      params_(profile.instrument_params),
      env_(std::move(environment)),
      start_offset_s_(start_offset_s),
      day_(env_.qnh_hpa, env_.isa_dev_c),
      last_(start) {
  if (!(params_.step_s > 0.0)) params_.step_s = 0.05;
  // The field of the origin on the default date (a flown flight has no start date of its own).
  const double year = magnetic_year(std::nullopt);
  variation_deg_ = effective_variation_deg(env_, year);
  dip_deg_ = effective_dip_deg(env_, year);
  engine_ = engine_constants(params_, profile_);
  ports_ = blocked_ports(env_);
  turbulence_ = parse_turbulence_level(env_.turbulence).value_or(TurbulenceLevel::None);
  step_gusts(start);
  const Inputs in = inputs_of(start, start, params_.step_s);
  // A port already blocked at the start traps the pressures of now.
  if (ports_.static_fail_s <= start_offset_s_) ports_.frozen_static_pa = in.air.pressure_pa;
  if (ports_.pitot_fail_s <= start_offset_s_) ports_.frozen_total_pa = total_pressure_pa(air_data(in));
  // Taken over in the air: the compass has settled on the aircraft as it flies.
  state_ = start_instruments(constants(), in, frames_of(flight_path(in, in.fs.roll_deg)), false);
  state_.kollsman_hpa = effective_kollsman_hpa(env_);
  last_inputs_ = in;
}

LiveInstruments::LiveInstruments(const AircraftProfile& profile, FlightEnvironment environment, double start_offset_s,
                                 const PointMassState& start, const InstrumentState& carried)
    : LiveInstruments(profile, std::move(environment), start_offset_s, start) {
  state_ = carried;
}

LiveInstruments::LiveInstruments(const AircraftProfile& profile, FlightEnvironment environment,
                                 const InstrumentState& state, const FlightInputs& at)
    : profile_(profile),
      params_(profile.instrument_params),
      env_(std::move(environment)),
      day_(env_.qnh_hpa, env_.isa_dev_c),
      state_(state),
      last_inputs_(at) {
  if (!(params_.step_s > 0.0)) params_.step_s = 0.05;
  engine_ = engine_constants(params_, profile_);
  ports_ = blocked_ports(env_);
  if (std::isfinite(ports_.static_fail_s) || std::isfinite(ports_.pitot_fail_s)) {
    // The pressures trapped before `at` are not known here: taken as those of now.
    ports_.frozen_static_pa = at.air.pressure_pa;
    ports_.frozen_total_pa = total_pressure_pa(air_data(at));
  }
}

InstrumentConstants LiveInstruments::constants() const {
  return {params_, engine_, ports_, profile_, env_.origin_lat_deg};
}

// The gusts of the step the aircraft has reached (the first at the start), and the aircraft's
// answer to them; the wheels hold it on the field.
void LiveInstruments::step_gusts(const PointMassState& now) {
  if (turbulence_ == TurbulenceLevel::None) return;
  const std::uint64_t seed = std::uint64_t(env_.turbulence_seed);
  gust_ = gust_step(gust_, turbulence_, seed, params_.step_s, gust_k_, now.position_m.z, now.tas_mps);
  const bool on_ground = gust_k_ > 0 && now.position_m.z < kGustGroundHeightM;
  gust_response_ = gust_response_step(gust_response_, gust_, gust_k_, params_.step_s, on_ground);
  ++gust_k_;
}

Inputs LiveInstruments::inputs_of(const PointMassState& now, const PointMassState& before, double dt_s) const {
  Inputs in;
  in.t_s = start_offset_s_ + now.t_s;
  FlightState& fs = in.fs;
  fs.t_s = in.t_s;
  fs.position = now.position_m;
  fs.tas_mps = now.tas_mps;
  fs.v_hor_mps = now.tas_mps * std::cos(now.path_angle_rad);
  fs.v_vert_mps = now.tas_mps * std::sin(now.path_angle_rad);
  fs.heading_deg = units::rad_to_deg(now.heading_rad);
  fs.turn_rate_dps = units::rad_to_deg(now.heading_rad - before.heading_rad) / dt_s;
  fs.pitch_deg = units::rad_to_deg(pitch_rad(now));
  fs.roll_deg = units::rad_to_deg(now.bank_rad);
  in.a_hor_mps2 = (fs.v_hor_mps - before.tas_mps * std::cos(before.path_angle_rad)) / dt_s;
  in.a_vert_mps2 = (fs.v_vert_mps - before.tas_mps * std::sin(before.path_angle_rad)) / dt_s;
  in.gust = gust_response_;
  // The gusts carry the aircraft up and down about its path, as on a replay.
  const double height_m = turbulence_ == TurbulenceLevel::None ? now.position_m.z : now.position_m.z + in.gust.height_m;
  in.air = day_.at_geometric(env_.field_elevation_m + height_m);
  fs.air = in.air;
  in.failures = active_failures(env_, in.t_s);
  in.variation_deg = variation_deg_;
  in.dip_deg = dip_deg_;
  in.throttle = now.throttle;
  return in;
}

void LiveInstruments::step(const PointMassState& now) {
  step_gusts(now);
  step(inputs_of(now, last_, params_.step_s));
  last_ = now;
}

void LiveInstruments::step(const Inputs& in) {
  // A port blocked during this step traps the pressures of its end.
  if (ports_.static_fail_s > last_inputs_.t_s && ports_.static_fail_s <= in.t_s)
    ports_.frozen_static_pa = in.air.pressure_pa;
  if (ports_.pitot_fail_s > last_inputs_.t_s && ports_.pitot_fail_s <= in.t_s)
    ports_.frozen_total_pa = total_pressure_pa(air_data(in));
  step_instruments(state_, constants(), in, last_inputs_.t_s, std::max(0.0, in.t_s - last_inputs_.t_s));
  ++state_.k;
  last_inputs_ = in;
}

RealReadings LiveInstruments::readings() const { return read_instruments(state_, constants(), last_inputs_); }

}  // namespace gyropanel
