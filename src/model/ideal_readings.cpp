// The ideal instrument mode: the seed's instruments (instruments.cpp) as the one readings type.
#include "gyropanel/model/instrument_readings.hpp"

#include "gyropanel/model/instruments.hpp"
#include "gyropanel/model/trajectory.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel {

RealReadings ideal_readings(const Trajectory& trajectory, const FlightEnvironment& env, double t_s) {
  const FlightState fs = trajectory.state_at(t_s);
  const AircraftProfile& prof = trajectory.profile();
  const Readings rd = read_instruments(fs, prof);
  RealReadings r;
  r.t_s = rd.t_s;
  r.maneuver = rd.maneuver;
  r.ias_kt = rd.airspeed_kt;
  r.tas_kt = rd.airspeed_kt;
  r.altimeter_ft = rd.altimeter.altitude_ft;
  r.kollsman_hpa = effective_kollsman_hpa(env);
  r.vsi_ind_fpm = rd.vsi_fpm;
  r.compass_ind_deg = rd.compass.heading_deg;
  r.heading_ind_deg = rd.compass.heading_deg;
  r.ai_pitch_deg = rd.attitude.pitch_deg;
  r.ai_roll_deg = rd.attitude.roll_deg;
  r.turn_ind_dps = fs.turn_rate_dps;
  r.ball_ind = rd.turn_slip.ball;
  r.oat_ind_c = rd.oat_c;
  r.rpm_ind = rd.rpm;
  const double v_cruise = units::kmh_to_mps(prof.cruise_speed_kmh);
  const double ratio = v_cruise > 0.0 ? fs.tas_mps / v_cruise : 0.0;
  r.fuel_flow_kgph = prof.burn_idle_kg_per_h + (prof.burn_cruise_kg_per_h - prof.burn_idle_kg_per_h) * ratio * ratio;
  r.tank_count = rd.tank_count;
  for (int i = 0; i < rd.tank_count; ++i) {
    r.tank_fuel_kg[std::size_t(i)] = rd.fuel_kg[std::size_t(i)];
    r.fuel_ind_kg += rd.fuel_kg[std::size_t(i)];
  }
  r.failures = active_failures(env, fs.t_s);
  r.bank_deg = fs.roll_deg;
  r.static_pressure_hpa = rd.pressure_hpa;
  r.mach = rd.mach;
  return r;
}

}  // namespace gyropanel
