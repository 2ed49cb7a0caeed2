// The fast trainer's engine and propeller (assets/aircraft/fast-trainer.toml's [instruments], a
// Tucano's): its tachometer never reads beyond the profile's rpm_max, the propeller's 2 000, in
// any bundled flight flown with it, the take-off roll's full power included; and full power
// turns exactly rpm_max at any speed (a governed propeller: the fixed-pitch law with b = 0).
#include <gtest/gtest.h>

#include <memory>

#include "gyropanel/model/aircraft_profile.hpp"
#include "gyropanel/model/real_instruments.hpp"
#include "gyropanel/model/table_reader.hpp"
#include "gyropanel/model/trajectory.hpp"
#include "support/test_support.hpp"

namespace gyropanel {
namespace {

const AircraftProfile& fast_trainer() {
  const AircraftProfile* p = bundled_aircraft_profile("fast-trainer");
  EXPECT_NE(p, nullptr);
  return *p;
}

TEST(FastTrainerEngine, FullPowerTurnsRpmMaxAtRestAndAtSpeed) {
  const AircraftProfile& p = fast_trainer();
  const RealInstrumentParams& q = p.instrument_params;
  const instrument_models::EngineConstants c = instrument_models::engine_constants(q, p);
  for (const double tas_mps : {0.0, 30.0, 124.5})
    EXPECT_NEAR(instrument_models::propeller_at(q, c, 1.0, tas_mps, 1.225).rpm, p.rpm_max, 1e-9) << tas_mps;
  EXPECT_GT(q.static_thrust_n, 2.0 * default_aircraft_profile().instrument_params.static_thrust_n);
}

TEST(FastTrainerEngine, ItsRpmStaysWithinRpmMaxInEveryBundledFlight) {
  const AircraftProfile& p = fast_trainer();
  for (const char* name :
       {"flight1.csv", "flight2.csv", "flight3.csv", "standard-rate-360.csv", "climb-3000m.csv", "aileron-roll.csv"}) {
    TableReadResult table = read_table_file(test::flight_path(name));
    ASSERT_TRUE(table.plan) << name;
    const FlightEnvironment env = table.plan->settings.environment;
    auto t = std::make_shared<const Trajectory>(*table.plan, p, SimOptions{});
    RealInstruments real(t, env, p.instrument_params);
    double highest = 0.0;
    for (double s = 0.0; s <= t->duration_s(); s += 0.05) highest = std::max(highest, real.readings_at(s).rpm_ind);
    // Within a thousandth of an RPM: the ISA's density at sea level, 1.225000018 kg/m^3 from its
    // constants, is a hair above rho0, so full power there turns 2000.0000013.
    EXPECT_LE(highest, p.rpm_max + 1e-3) << name << " over by " << highest - p.rpm_max;
    EXPECT_GT(highest, p.rpm_idle) << name;
  }
}

}  // namespace
}  // namespace gyropanel
