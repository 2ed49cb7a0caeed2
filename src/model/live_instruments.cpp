// The real instruments on a flight being flown (live_instruments.hpp): the step and the
// readings of real_instruments.cpp over inputs made from the point-mass aircraft's states.
#include "gyropanel/model/live_instruments.hpp"

#include <algorithm>
#include <cmath>

#include "gyropanel/model/instrument_models/frames.hpp"
#include "gyropanel/model/instrument_models/vacuum.hpp"
#include "gyropanel/model/magnetic_field.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel {
namespace {

using namespace instrument_models;
using Inputs = FlightInputs;

bool failed(const Inputs& in, FailureKind kind) { return (in.failures & failure_bit(kind)) != 0; }

FlightPathInputs flight_path(const Inputs& in, double bank_deg) {
  return {in.fs.heading_deg,   in.fs.pitch_deg, bank_deg,      in.fs.v_hor_mps,
          in.fs.turn_rate_dps, in.a_hor_mps2,   in.a_vert_mps2};
}

AirDataInputs air_data(const Inputs& in) { return {in.t_s, in.fs.tas_mps, in.air}; }

EngineInputs engine_inputs(const Inputs& in, const Frames& fr) {
  return {in.fs.tas_mps,    in.air.density_kgm3, -fr.f_body_mps2.z, in.fs.v_hor_mps,
          in.fs.v_vert_mps, in.a_hor_mps2,       in.a_vert_mps2};
}

}  // namespace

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
  const Inputs in = inputs_of(start, start, params_.step_s);
  // A port already blocked at the start traps the pressures of now.
  if (ports_.static_fail_s <= start_offset_s_) ports_.frozen_static_pa = in.air.pressure_pa;
  if (ports_.pitot_fail_s <= start_offset_s_) ports_.frozen_total_pa = total_pressure_pa(air_data(in));
  const Frames fr = frames_of(flight_path(in, in.fs.roll_deg));
  state_.kollsman_hpa = effective_kollsman_hpa(env_);
  state_.roll_in.bank_deg = in.fs.roll_deg;
  state_.ball = slip_ball_start(fr, params_);
  state_.attitude = attitude_gyro_start(params_, in.fs.roll_deg, in.fs.pitch_deg);
  state_.compass = compass_start(compass_target_deg(fr, variation_deg_, dip_deg_));
  heading_gyro_set(state_.heading, state_.compass.card_deg, in.fs.heading_deg - variation_deg_);
  state_.vsi = vsi_start(static_port_altitude_m(ports_, air_data(in)));
  state_.engine = engine_start(params_, engine_, engine_inputs(in, fr));
  last_inputs_ = in;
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
  in.air = day_.at_geometric(env_.field_elevation_m + now.position_m.z);
  fs.air = in.air;
  in.failures = active_failures(env_, in.t_s);
  return in;
}

void LiveInstruments::step(const PointMassState& now) {
  const RealInstrumentParams& p = params_;
  const double dt = p.step_s;
  const Inputs in = inputs_of(now, last_, dt);
  // A port blocked during this step traps the pressures of its end.
  if (ports_.static_fail_s > last_inputs_.t_s && ports_.static_fail_s <= in.t_s)
    ports_.frozen_static_pa = in.air.pressure_pa;
  if (ports_.pitot_fail_s > last_inputs_.t_s && ports_.pitot_fail_s <= in.t_s)
    ports_.frozen_total_pa = total_pressure_pa(air_data(in));
  const double pitch = in.fs.pitch_deg;
  InstrumentState& s = state_;
  roll_in_step(s.roll_in, p, in.fs.roll_deg, dt);
  const double bank = s.roll_in.bank_deg;
  const Frames fr = frames_of(flight_path(in, bank));
  slip_ball_step(s.ball, p, fr, dt);
  const bool powered = !failed(in, FailureKind::Electrical);
  turn_coordinator_step(s.turn, p, {in.fs.turn_rate_dps, s.roll_in.roll_rate_dps, powered, dt});
  engine_step(s.engine, p, engine_, engine_inputs(in, fr), last_inputs_.t_s, dt);
  const double suction = engine_.has_engine ? vacuum_suction(p, s.engine.rpm, failed(in, FailureKind::Vacuum))
                         : (powered && !failed(in, FailureKind::Vacuum)) ? 1.0
                                                                         : 0.0;
  attitude_gyro_step(s.attitude, p, {bank, pitch, fr.f_body_mps2, suction, dt});
  heading_gyro_step(s.heading, p, {suction, env_.origin_lat_deg, in.fs.turn_rate_dps, dt});
  compass_step(s.compass, p, compass_target_deg(fr, variation_deg_, dip_deg_), dt);
  vsi_step(s.vsi, p, static_port_altitude_m(ports_, air_data(in)), dt);
  ++s.k;
  last_ = now;
  last_inputs_ = in;
}

RealReadings LiveInstruments::readings() const {
  const RealInstrumentParams& p = params_;
  const Inputs& in = last_inputs_;
  const InstrumentState& s = state_;
  RealReadings r;
  r.t_s = in.t_s;
  const AirDataReading air = air_data_read(ports_, p, air_data(in), s.kollsman_hpa);
  r.ias_kt = air.ias_kt;
  r.tas_kt = air.tas_kt;
  r.kollsman_hpa = s.kollsman_hpa;
  r.altimeter_ft = air.altimeter_ft;
  r.vsi_ind_fpm = vsi_read_fpm(s.vsi, p, static_port_altitude_m(ports_, air_data(in)));
  r.mach = air.mach;
  r.oat_ind_c = air.oat_c;
  r.compass_ind_deg = compass_read_deg(s.compass);
  r.heading_ind_deg = heading_gyro_read_deg(s.heading, in.fs.heading_deg - variation_deg_);
  const AttitudeGyroReading ai = attitude_gyro_read(s.attitude, p, s.roll_in.bank_deg, in.fs.pitch_deg);
  r.ai_roll_deg = ai.roll_deg;
  r.ai_pitch_deg = ai.pitch_deg;
  r.turn_ind_dps = turn_needle_read_dps(s.turn, p);
  r.ball_ind = slip_ball_read(s.ball);
  const EngineReading engine = engine_read(s.engine, engine_, profile_);
  r.rpm_ind = engine.rpm;
  r.fuel_flow_kgph = engine.flow_kgph;
  r.fuel_ind_kg = engine.fuel_kg;
  r.tank_count = engine.tank_count;
  r.tank_fuel_kg = engine.tank_fuel_kg;
  r.failures = in.failures;
  r.engine_stopped = s.engine.stopped;
  r.fuel_exhausted_at_s = s.engine.exhausted_at_s;
  r.ai_tumbled = s.attitude.tumbled;
  r.ai_caged = s.attitude.caged;
  r.turn_off_flag = failed(in, FailureKind::Electrical);
  r.bank_deg = s.roll_in.bank_deg;
  r.static_pressure_hpa = units::pa_to_hpa(in.air.pressure_pa);
  r.engine_power_kw = s.engine.power_w / 1000.0;
  r.ai_spin = s.attitude.spin;
  r.hi_spin = s.heading.spin;
  r.tc_spin = s.turn.spin;
  return r;
}

}  // namespace gyropanel
