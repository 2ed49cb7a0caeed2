#pragma once
// The pitot-static system and the air data it gives: static and total pressure (each frozen
// at the value of its failure time once that port is blocked), IAS = CAS of their difference,
// altimeter = pressure altitude against the Kollsman window, OAT = static temperature plus the
// ram rise. It has no dynamic state (the blocked pressures are constants of the flight).
#include <limits>

#include "gyropanel/model/atmosphere.hpp"
#include "gyropanel/model/real_environment.hpp"
#include "gyropanel/model/real_instrument_params.hpp"

namespace gyropanel::instrument_models {

struct PitotStaticPorts {
  double static_fail_s = std::numeric_limits<double>::infinity();  // +inf: never blocked
  double pitot_fail_s = std::numeric_limits<double>::infinity();
  double frozen_static_pa = 0.0;  // the pressures trapped at those times
  double frozen_total_pa = 0.0;
};

struct AirDataInputs {
  double t_s = 0.0;
  double tas_mps = 0.0;
  IsaState air;  // of the day, at the aircraft
};

struct AirDataReading {
  double ias_kt = 0.0;
  double tas_kt = 0.0;
  double altimeter_ft = 0.0;
  double mach = 0.0;
  double oat_c = 0.0;
};

// The first failure time of each port; the caller traps the pressures of those times (the
// static pressure, total_pressure_pa) in frozen_static_pa and frozen_total_pa.
PitotStaticPorts blocked_ports(const FlightEnvironment& env);
double total_pressure_pa(const AirDataInputs& in);  // static + impact pressure
double measured_static_pa(const PitotStaticPorts& ports, const AirDataInputs& in);
double measured_total_pa(const PitotStaticPorts& ports, const AirDataInputs& in);
// The standard pressure altitude of the static port (the VSI's input).
double static_port_altitude_m(const PitotStaticPorts& ports, const AirDataInputs& in);
AirDataReading air_data_read(const PitotStaticPorts& ports, const RealInstrumentParams& p, const AirDataInputs& in,
                             double kollsman_hpa);

}  // namespace gyropanel::instrument_models
