// The pitot-static system: air data of a sound system and of blocked ports.
#include "gyropanel/model/instrument_models/pitot_static.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/test_constants.hpp"

namespace gyropanel::instrument_models {
namespace {

using test::kR, test::kGamma, test::kT0, test::kP0, test::kKt;

IsaState air_at(double pressure_pa, double temperature_k) {
  return {temperature_k, pressure_pa, pressure_pa / (kR * temperature_k), std::sqrt(kGamma * kR * temperature_k)};
}
AirDataInputs at(double t_s, double tas_kt, IsaState air) { return {t_s, tas_kt * kKt, air}; }

TEST(PitotStatic, IasIsTasAtSeaLevelOnAStandardDay) {
  const RealInstrumentParams p;
  const AirDataReading r = air_data_read(PitotStaticPorts{}, p, at(0.0, 100.0, air_at(kP0, kT0)), 1013.25);
  EXPECT_NEAR(r.ias_kt, 100.0, 1e-6);
  EXPECT_NEAR(r.tas_kt, 100.0, 1e-9);
  EXPECT_NEAR(r.altimeter_ft, 0.0, 1e-6);
}

TEST(PitotStatic, IasIsBelowTasInThinAir) {
  const RealInstrumentParams p;
  const AirDataReading r = air_data_read(PitotStaticPorts{}, p, at(0.0, 100.0, air_at(70000.0, 268.0)), 1013.25);
  EXPECT_LT(r.ias_kt, 90.0);
}

TEST(PitotStatic, AltimeterReadsZeroWhenSetToTheStaticPressure) {
  const RealInstrumentParams p;
  const AirDataReading r = air_data_read(PitotStaticPorts{}, p, at(0.0, 0.0, air_at(95000.0, 280.0)), 950.0);
  EXPECT_NEAR(r.altimeter_ft, 0.0, 1e-6);
  // The standard atmosphere's troposphere: 1 hPa is about 27 ft near sea level.
  const AirDataReading one_hpa_low =
      air_data_read(PitotStaticPorts{}, p, at(0.0, 0.0, air_at(kP0 - 100.0, kT0)), 1013.25);
  EXPECT_NEAR(one_hpa_low.altimeter_ft, 27.3, 0.2);
}

TEST(PitotStatic, OatIsTheStaticTemperaturePlusTheRamRise) {
  RealInstrumentParams p;
  p.oat_recovery_factor = 0.9;
  const IsaState air = air_at(80000.0, 270.0);
  const AirDataReading r = air_data_read(PitotStaticPorts{}, p, at(0.0, 150.0, air), 1013.25);
  const double mach = 150.0 * kKt / air.speed_of_sound_mps;
  EXPECT_NEAR(r.mach, mach, 1e-12);
  EXPECT_NEAR(r.oat_c, 270.0 * (1.0 + 0.2 * 0.9 * mach * mach) - 273.15, 1e-9);
}

TEST(PitotStatic, BlockedPortsAreTheFirstFailureOfEach) {
  FlightEnvironment env;
  env.failures = {{FailureKind::Static, 50.0}, {FailureKind::Static, 20.0}, {FailureKind::Vacuum, 5.0}};
  const PitotStaticPorts ports = blocked_ports(env);
  EXPECT_EQ(ports.static_fail_s, 20.0);
  EXPECT_TRUE(std::isinf(ports.pitot_fail_s));
}

TEST(PitotStatic, ABlockedStaticPortFreezesTheAltimeterAndFalsifiesTheAirspeed) {
  const RealInstrumentParams p;
  PitotStaticPorts ports;
  ports.static_fail_s = 10.0;
  ports.frozen_static_pa = 90000.0;
  const AirDataInputs before = at(9.0, 100.0, air_at(92000.0, 280.0));
  const AirDataInputs after = at(10.0, 100.0, air_at(85000.0, 275.0));  // climbed since
  EXPECT_EQ(measured_static_pa(ports, before), 92000.0);
  EXPECT_EQ(measured_static_pa(ports, after), 90000.0);
  const AirDataReading frozen = air_data_read(ports, p, after, 1013.25);
  const AirDataReading sound = air_data_read(PitotStaticPorts{}, p, at(10.0, 100.0, air_at(90000.0, 275.0)), 1013.25);
  EXPECT_EQ(frozen.altimeter_ft, sound.altimeter_ft);
  // The static pressure trapped is higher than outside: the airspeed reads low in a climb.
  EXPECT_LT(frozen.ias_kt, air_data_read(PitotStaticPorts{}, p, after, 1013.25).ias_kt);
}

TEST(PitotStatic, ABlockedPitotReadsLikeAnAltimeter) {
  const RealInstrumentParams p;
  PitotStaticPorts ports;
  ports.pitot_fail_s = 0.0;
  ports.frozen_total_pa = total_pressure_pa(at(0.0, 100.0, air_at(90000.0, 280.0)));
  const double low = air_data_read(ports, p, at(1.0, 100.0, air_at(90000.0, 280.0)), 1013.25).ias_kt;
  const double high = air_data_read(ports, p, at(2.0, 100.0, air_at(85000.0, 275.0)), 1013.25).ias_kt;
  const double slow = air_data_read(ports, p, at(3.0, 60.0, air_at(90000.0, 280.0)), 1013.25).ias_kt;
  EXPECT_GT(high, low + 10.0);  // climbing raises it
  EXPECT_EQ(slow, low);         // the airspeed does not move it
  EXPECT_NEAR(low, air_data_read(PitotStaticPorts{}, p, at(0.0, 100.0, air_at(90000.0, 280.0)), 1013.25).ias_kt, 1e-9);
}

TEST(PitotStatic, TheVsiSeesTheStaticPortsPressureAltitude) {
  PitotStaticPorts ports;
  ports.static_fail_s = 0.0;
  ports.frozen_static_pa = kP0;
  EXPECT_NEAR(static_port_altitude_m(ports, at(5.0, 0.0, air_at(80000.0, 270.0))), 0.0, 1e-6);
  EXPECT_NEAR(static_port_altitude_m(PitotStaticPorts{}, at(5.0, 0.0, air_at(kP0, kT0))), 0.0, 1e-6);
  const double h = static_port_altitude_m(PitotStaticPorts{}, at(5.0, 0.0, air_at(89874.6, 281.65)));
  EXPECT_NEAR(h, 1000.0, 0.5);  // ISA: 898.746 hPa at 1000 m
}

}  // namespace
}  // namespace gyropanel::instrument_models
