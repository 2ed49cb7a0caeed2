#include "gyropanel/model/instrument_models/pitot_static.hpp"

#include <algorithm>

#include "gyropanel/model/real_air_data.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel::instrument_models {

PitotStaticPorts blocked_ports(const FlightEnvironment& env) {
  PitotStaticPorts ports;
  for (const Failure& f : env.failures) {
    if (f.kind == FailureKind::Static) ports.static_fail_s = std::min(ports.static_fail_s, f.from_s);
    if (f.kind == FailureKind::Pitot) ports.pitot_fail_s = std::min(ports.pitot_fail_s, f.from_s);
  }
  return ports;
}

double total_pressure_pa(const AirDataInputs& in) {
  return in.air.pressure_pa + air::impact_pressure_pa(in.tas_mps, in.air.pressure_pa, in.air.temperature_k);
}

double measured_static_pa(const PitotStaticPorts& ports, const AirDataInputs& in) {
  return in.t_s >= ports.static_fail_s ? ports.frozen_static_pa : in.air.pressure_pa;
}

double measured_total_pa(const PitotStaticPorts& ports, const AirDataInputs& in) {
  return in.t_s >= ports.pitot_fail_s ? ports.frozen_total_pa : total_pressure_pa(in);
}

double static_port_altitude_m(const PitotStaticPorts& ports, const AirDataInputs& in) {
  return air::standard_pressure_altitude_m(measured_static_pa(ports, in));
}

AirDataReading air_data_read(const PitotStaticPorts& ports, const RealInstrumentParams& p, const AirDataInputs& in,
                             double kollsman_hpa) {
  const double ps = measured_static_pa(ports, in);
  const double pt = measured_total_pa(ports, in);
  AirDataReading r;
  r.ias_kt = units::mps_to_kt(air::cas_from_impact_pressure_mps(pt - ps));
  r.tas_kt = units::mps_to_kt(in.tas_mps);
  r.altimeter_ft = units::m_to_ft(air::altimeter_indicated_m(ps, kollsman_hpa));
  r.mach = in.air.speed_of_sound_mps > 0.0 ? in.tas_mps / in.air.speed_of_sound_mps : 0.0;
  r.oat_c = units::kelvin_to_celsius(air::ram_temperature_k(in.air.temperature_k, r.mach, p.oat_recovery_factor));
  return r;
}

}  // namespace gyropanel::instrument_models
