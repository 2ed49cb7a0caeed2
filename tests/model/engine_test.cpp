// The engine, propeller and fuel: the power the flight needs against the drag polar computed
// here, the propeller's calibration points, the fuel burnt at BSFC x power, dry tanks.
#include "gyropanel/model/instrument_models/engine.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/level_flight_oracle.hpp"
#include "support/test_constants.hpp"

namespace gyropanel::instrument_models {
namespace {

using test::kG, test::kRho0, test::level_power_w;

EngineInputs level_at(double v, double rho = kRho0) { return {v, rho, kG, v, 0.0, 0.0, 0.0}; }

EngineConstants with_fuel(double kg) {
  EngineConstants c = engine_constants(RealInstrumentParams{}, default_aircraft_profile());
  c.initial_fuel_kg = kg;
  c.has_tanks = true;
  return c;
}

TEST(Engine, PropellerTurnsItsCalibrationRpmsAtFullPower) {
  const RealInstrumentParams p;
  const AircraftProfile& profile = default_aircraft_profile();
  const EngineConstants c = engine_constants(p, profile);
  const double full_w = p.max_power_kw * 1000.0;
  EXPECT_NEAR(60.0 * prop_speed_rps(full_w, 0.0, 1.0, c.prop_k, c.prop_b), p.static_rpm_full_power, 1e-6);
  const double v_m = p.full_power_rpm_max_speed_kt * 1852.0 / 3600.0;
  EXPECT_NEAR(60.0 * prop_speed_rps(full_w, v_m, 1.0, c.prop_k, c.prop_b), profile.rpm_max, 1e-6);
  EXPECT_NEAR(60.0 * prop_speed_rps(c.idle_power_w, 0.0, 1.0, c.prop_k, c.prop_b), profile.rpm_idle, 1e-6);
}

TEST(Engine, PropellerAbsorbsThePowerAtTheRpmItTurns) {
  const EngineConstants c = engine_constants(RealInstrumentParams{}, default_aircraft_profile());
  const double sigma = 0.8, v = 50.0, power_w = 60000.0;
  const double n = prop_speed_rps(power_w, v, sigma, c.prop_k, c.prop_b);
  EXPECT_NEAR(c.prop_k * sigma * (n * n * n - c.prop_b * v * n * n), power_w, 1e-6);
  EXPECT_EQ(prop_speed_rps(0.0, v, sigma, c.prop_k, c.prop_b), c.prop_b * v);  // windmilling
}

TEST(Engine, GivesThePowerLevelFlightNeedsFromTheDragPolar) {
  const RealInstrumentParams p;
  const EngineConstants c = with_fuel(100.0);
  const EngineState s = engine_start(p, c, level_at(50.0));
  const double need_w = level_power_w(p, 50.0, kRho0);
  ASSERT_GT(need_w, c.idle_power_w);
  ASSERT_LT(need_w, p.max_power_kw * 1000.0);
  EXPECT_NEAR(s.power_w, need_w, 1e-6);
  EXPECT_NEAR(s.flow_kgph, p.bsfc_kg_per_kwh * need_w / 1000.0, 1e-9);
  // It starts at its equilibrium: the RPM whose propeller absorbs that power.
  const double n = s.rpm / 60.0;
  EXPECT_NEAR(c.prop_k * (n * n * n - c.prop_b * 50.0 * n * n), need_w, 1e-6);
  EXPECT_FALSE(s.stopped);
}

TEST(Engine, ClimbNeedsTheWeightTimesTheClimbRateMoreAndAccelerationMore) {
  const RealInstrumentParams p;
  const EngineConstants c = with_fuel(100.0);
  const double level_w = engine_point(p, c, level_at(50.0), false).power_w;
  EngineInputs climb = level_at(50.0);
  climb.v_vert_mps = 2.0;
  EXPECT_NEAR(engine_point(p, c, climb, false).power_w - level_w, p.mass_kg * kG * 2.0 / p.prop_efficiency, 1e-6);
  EngineInputs faster = level_at(50.0);
  faster.a_hor_mps2 = 0.5;
  EXPECT_NEAR(engine_point(p, c, faster, false).power_w - level_w, p.mass_kg * 50.0 * 0.5 / p.prop_efficiency, 1e-6);
}

TEST(Engine, HoldsThePowerBetweenIdleAndWhatTheThinAirAllows) {
  const RealInstrumentParams p;
  const EngineConstants c = with_fuel(100.0);
  EngineInputs descent = level_at(50.0);
  descent.v_vert_mps = -10.0;
  EXPECT_EQ(engine_point(p, c, descent, false).power_w, c.idle_power_w);
  EngineInputs steep_climb = level_at(50.0, 0.9);
  steep_climb.v_vert_mps = 20.0;
  const double sigma = 0.9 / kRho0;
  EXPECT_NEAR(engine_point(p, c, steep_climb, false).power_w, p.max_power_kw * 1000.0 * (1.132 * sigma - 0.132), 1e-6);
  EXPECT_EQ(engine_point(p, c, level_at(50.0), true).power_w, 0.0);  // stopped
}

TEST(Engine, BurnsBsfcTimesPower) {
  const RealInstrumentParams p;
  const EngineConstants c = with_fuel(100.0);
  EngineState s = engine_start(p, c, level_at(50.0));
  for (int i = 0; i < 1200; ++i) engine_step(s, p, c, level_at(50.0), i * 0.05, 0.05);  // one minute
  const double flow_kgph = p.bsfc_kg_per_kwh * level_power_w(p, 50.0, kRho0) / 1000.0;
  EXPECT_NEAR(s.flow_kgph, flow_kgph, 1e-9);
  EXPECT_NEAR(100.0 - s.fuel_kg, flow_kgph / 60.0, 1e-9);
}

TEST(Engine, StopsWhenTheTanksRunDryAtTheTimeFoundWithinTheStepAndWindmills) {
  const RealInstrumentParams p;
  const EngineConstants c = with_fuel(0.01);
  EngineState s = engine_start(p, c, level_at(50.0));
  const double lasts_s = 0.01 / (s.flow_kgph / 3600.0);
  int i = 0;
  for (; i < 100000 && !s.stopped; ++i) engine_step(s, p, c, level_at(50.0), i * 0.05, 0.05);
  ASSERT_TRUE(s.stopped);
  EXPECT_NEAR(s.exhausted_at_s, lasts_s, 1e-9);
  EXPECT_EQ(i, int(std::ceil(lasts_s / 0.05)));
  EXPECT_EQ(s.fuel_kg, 0.0);
  EXPECT_EQ(s.power_w, 0.0);
  EXPECT_EQ(s.flow_kgph, 0.0);
  for (int j = 0; j < 400; ++j) engine_step(s, p, c, level_at(50.0), (i + j) * 0.05, 0.05);
  EXPECT_NEAR(s.rpm, 60.0 * c.prop_b * 50.0, 1e-3);
}

TEST(Engine, StartsStoppedWithEmptyTanksAndRunsWithoutTanks) {
  const RealInstrumentParams p;
  const EngineState dry = engine_start(p, with_fuel(0.0), level_at(50.0));
  EXPECT_TRUE(dry.stopped);
  EXPECT_EQ(dry.exhausted_at_s, 0.0);
  EXPECT_EQ(dry.power_w, 0.0);
  EngineConstants no_tanks = with_fuel(0.0);
  no_tanks.has_tanks = false;
  EngineState s = engine_start(p, no_tanks, level_at(50.0));
  engine_step(s, p, no_tanks, level_at(50.0), 0.0, 60.0);
  EXPECT_FALSE(s.stopped);
  EXPECT_GT(s.power_w, 0.0);
}

TEST(Engine, AGliderTurnsNoRpmBurnsNothingAndNeverRunsDry) {
  const AircraftProfile& glider = *bundled_aircraft_profile("glider");
  const RealInstrumentParams& p = glider.instrument_params;
  const EngineConstants c = engine_constants(p, glider);
  EXPECT_FALSE(c.has_engine);
  EXPECT_FALSE(c.has_tanks);
  // A climb at 30 m/s needs power a trainer's engine would give; the glider has none.
  const EngineInputs climb{30.0, kRho0, kG, 29.0, 3.0, 0.5, 0.0};
  EngineState s = engine_start(p, c, climb);
  for (int i = 0; i < 600; ++i) engine_step(s, p, c, climb, i * 1.0, 1.0);
  EXPECT_EQ(s.rpm, 0.0);
  EXPECT_EQ(s.power_w, 0.0);
  EXPECT_EQ(s.flow_kgph, 0.0);
  EXPECT_FALSE(s.stopped);
  EXPECT_TRUE(std::isnan(s.exhausted_at_s));
  const EngineReading r = engine_read(s, c, glider);
  EXPECT_EQ(r.tank_count, 0);
  EXPECT_EQ(r.fuel_kg, 0.0);
  // The same inputs in the trainer do turn its engine (the test could fail).
  const EngineConstants t = engine_constants(RealInstrumentParams{}, default_aircraft_profile());
  EXPECT_GT(engine_start(RealInstrumentParams{}, t, climb).rpm, 1000.0);
}

TEST(Engine, ReadsEachTankInProportionToWhatIsLeft) {
  AircraftProfile profile = default_aircraft_profile();
  profile.tanks.resize(2);
  profile.tanks[0].initial_kg = 60.0;
  profile.tanks[1].initial_kg = 20.0;
  const EngineConstants c = engine_constants(RealInstrumentParams{}, profile);
  EngineState s;
  s.fuel_kg = 40.0;
  const EngineReading r = engine_read(s, c, profile);
  EXPECT_EQ(r.tank_count, 2);
  EXPECT_NEAR(r.tank_fuel_kg[0], 30.0, 1e-12);
  EXPECT_NEAR(r.tank_fuel_kg[1], 10.0, 1e-12);
  EXPECT_EQ(r.fuel_kg, 40.0);
}

}  // namespace
}  // namespace gyropanel::instrument_models
