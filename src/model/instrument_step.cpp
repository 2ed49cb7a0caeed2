// One step of the real instruments and their readings (instrument_step.hpp), in the order of
// real_instruments.cpp's description: roll-in, frames, ball and turn coordinator, engine, the
// vacuum it drives and the vacuum gyros, compass and VSI.
#include "gyropanel/model/instrument_step.hpp"

#include <algorithm>
#include <cmath>

#include "gyropanel/model/instrument_models/vacuum.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel::instrument_models {
namespace {

bool failed(const FlightInputs& in, FailureKind kind) { return (in.failures & failure_bit(kind)) != 0; }

// Without an engine there is no vacuum pump: a glider's gyros are electric (a vacuum failure
// still stops their drive, as an electrical one does).
double suction_of(const InstrumentConstants& c, const InstrumentState& s, const FlightInputs& in) {
  const bool powered = !failed(in, FailureKind::Electrical);
  return c.engine.has_engine ? vacuum_suction(c.params, s.engine.rpm, failed(in, FailureKind::Vacuum))
         : (powered && !failed(in, FailureKind::Vacuum)) ? 1.0
                                                         : 0.0;
}

}  // namespace

double gusted_bank_deg(const FlightInputs& in, double bank_deg) {
  return in.gust.bank_deg == 0.0 ? bank_deg : bank_deg + in.gust.bank_deg;
}

double gusted_pitch_deg(const FlightInputs& in) {
  return in.gust.pitch_deg == 0.0 ? in.fs.pitch_deg : in.fs.pitch_deg + in.gust.pitch_deg;
}

AirDataInputs air_data(const FlightInputs& in) { return {in.t_s, in.fs.tas_mps + in.gust.u_mps, in.air}; }

FlightPathInputs flight_path(const FlightInputs& in, double bank_deg) {
  return {in.fs.heading_deg,   in.fs.pitch_deg, bank_deg,      in.fs.v_hor_mps,
          in.fs.turn_rate_dps, in.a_hor_mps2,   in.a_vert_mps2};
}

EngineInputs engine_inputs(const FlightInputs& in, const Frames& fr) {
  return {in.fs.tas_mps, in.air.density_kgm3, -fr.f_body_mps2.z, in.fs.v_hor_mps, in.fs.v_vert_mps,
          in.a_hor_mps2, in.a_vert_mps2,      in.take_off_roll,  in.throttle};
}

InstrumentState start_instruments(const InstrumentConstants& c, const FlightInputs& in, const Frames& compass_frames,
                                  bool throttle_open_from_start) {
  const RealInstrumentParams& p = c.params;
  const double bank_deg = in.fs.roll_deg;
  const double magnetic_heading_deg = in.fs.heading_deg - in.variation_deg;
  const Frames fr = frames_of(flight_path(in, bank_deg));
  InstrumentState s;
  s.k = 0;
  s.roll_in.bank_deg = bank_deg;
  s.ball = slip_ball_start(fr, p);
  s.turn.needle_dps = in.fs.turn_rate_dps;
  s.attitude = attitude_gyro_start(p, bank_deg, in.fs.pitch_deg);
  s.compass = compass_start(compass_target_deg(compass_frames, in.variation_deg, in.dip_deg));
  heading_gyro_set(s.heading, s.compass.card_deg, magnetic_heading_deg);
  s.vsi = vsi_start(static_port_altitude_m(c.ports, air_data(in)));
  EngineInputs engine_in = engine_inputs(in, fr);
  engine_in.take_off_roll = engine_in.take_off_roll || throttle_open_from_start;
  s.engine = engine_start(p, c.engine, engine_in);
  return s;
}

void step_instruments(InstrumentState& s, const InstrumentConstants& c, const FlightInputs& in, double t_from_s,
                      double dt) {
  const RealInstrumentParams& p = c.params;
  const double pitch = gusted_pitch_deg(in);
  roll_in_step(s.roll_in, p, in.fs.roll_deg, dt);
  const double bank = gusted_bank_deg(in, s.roll_in.bank_deg);
  const Frames fr = frames_of(flight_path(in, bank));
  slip_ball_step(s.ball, p, fr, dt);
  const bool powered = !failed(in, FailureKind::Electrical);
  const double roll_rate_dps =
      in.gust.roll_rate_dps == 0.0 ? s.roll_in.roll_rate_dps : s.roll_in.roll_rate_dps + in.gust.roll_rate_dps;
  turn_coordinator_step(s.turn, p, {in.fs.turn_rate_dps, roll_rate_dps, powered, dt});
  engine_step(s.engine, p, c.engine, engine_inputs(in, fr), t_from_s, dt);
  const double suction = suction_of(c, s, in);
  attitude_gyro_step(s.attitude, p, {bank, pitch, fr.f_body_mps2, suction, dt});
  heading_gyro_step(s.heading, p, {suction, c.origin_lat_deg, in.fs.turn_rate_dps, dt});
  compass_step(s.compass, p, compass_target_deg(fr, in.variation_deg, in.dip_deg), dt);
  vsi_step(s.vsi, p, static_port_altitude_m(c.ports, air_data(in)), dt);
}

RealReadings read_instruments(const InstrumentState& s, const InstrumentConstants& c, const FlightInputs& in) {
  const RealInstrumentParams& p = c.params;
  RealReadings r;
  r.t_s = in.t_s;
  r.maneuver = in.fs.maneuver;
  const AirDataReading air = air_data_read(c.ports, p, air_data(in), s.kollsman_hpa);
  r.ias_kt = air.ias_kt;
  r.tas_kt = air.tas_kt;
  r.kollsman_hpa = s.kollsman_hpa;
  r.altimeter_ft = air.altimeter_ft;
  r.vsi_ind_fpm = vsi_read_fpm(s.vsi, p, static_port_altitude_m(c.ports, air_data(in)));
  r.mach = air.mach;
  r.oat_ind_c = air.oat_c;
  r.compass_ind_deg = compass_read_deg(s.compass);
  r.heading_ind_deg = heading_gyro_read_deg(s.heading, in.fs.heading_deg - in.variation_deg);
  const double bank_deg = gusted_bank_deg(in, s.roll_in.bank_deg);
  const AttitudeGyroReading ai = attitude_gyro_read(s.attitude, p, bank_deg, gusted_pitch_deg(in));
  r.ai_roll_deg = ai.roll_deg;
  r.ai_pitch_deg = ai.pitch_deg;
  r.turn_ind_dps = turn_needle_read_dps(s.turn, p);
  r.ball_ind = slip_ball_read(s.ball);
  const EngineReading engine = engine_read(s.engine, c.engine, c.profile);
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
  r.bank_deg = bank_deg;
  r.static_pressure_hpa = units::pa_to_hpa(in.air.pressure_pa);
  r.engine_power_kw = s.engine.power_w / 1000.0;
  r.ai_spin = s.attitude.spin;
  r.hi_spin = s.heading.spin;
  r.tc_spin = s.turn.spin;
  return r;
}

}  // namespace gyropanel::instrument_models
