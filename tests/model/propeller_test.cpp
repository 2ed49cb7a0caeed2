// The fixed-pitch propeller's thrust against its closed forms, and the engine's RPM on the
// standard-rate-360 flight: full throttle on the take-off roll, and in the climb and cruise the
// power the flight needs, recomputed here as the model before the propeller had thrust did
// (shaft power = (D V + m g v_vert) / eta, the cubic of the propeller solved by bisection).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "gyropanel/model/atmosphere.hpp"
#include "gyropanel/model/instrument_models/engine.hpp"
#include "gyropanel/model/real_instruments.hpp"
#include "gyropanel/model/table_reader.hpp"
#include "support/plan_builders.hpp"
#include "support/test_constants.hpp"

namespace gyropanel {
namespace {

using namespace instrument_models;

using test::kG, test::kRho0, test::kKt;

struct Engine {
  RealInstrumentParams p;
  AircraftProfile profile = default_aircraft_profile();
  EngineConstants c = engine_constants(p, profile);
};

TEST(Propeller, FullThrottleAtRestGivesTheStaticThrustAtTheStaticRpm) {
  const Engine e;
  const PropellerPoint at_rest = propeller_at(e.p, e.c, 1.0, 0.0, kRho0);
  EXPECT_NEAR(at_rest.thrust_n, e.p.static_thrust_n, 1e-6);
  EXPECT_NEAR(at_rest.rpm, e.p.static_rpm_full_power, 1e-6);
  EXPECT_NEAR(at_rest.power_w, e.p.max_power_kw * 1000.0, 1e-6);
}

// At full_power_rpm_max_speed_kt full power turns rpm_max with thrust power = eta x shaft power.
TEST(Propeller, FullThrottleAtTheCalibrationSpeedGivesThePropellersEfficiency) {
  const Engine e;
  const double v = e.p.full_power_rpm_max_speed_kt * kKt;
  const PropellerPoint fast = propeller_at(e.p, e.c, 1.0, v, kRho0);
  EXPECT_NEAR(fast.rpm, e.profile.rpm_max, 1e-6);
  EXPECT_NEAR(fast.thrust_n * v, e.p.prop_efficiency * e.p.max_power_kw * 1000.0, 1e-6);
}

TEST(Propeller, ThrustLapsesWithSpeedWhileTheRpmClimbs) {
  const Engine e;
  PropellerPoint before = propeller_at(e.p, e.c, 1.0, 0.0, kRho0);
  for (double kt = 5.0; kt <= 140.0; kt += 5.0) {
    const PropellerPoint now = propeller_at(e.p, e.c, 1.0, kt * kKt, kRho0);
    EXPECT_LT(now.thrust_n, before.thrust_n) << kt;
    EXPECT_GT(now.rpm, before.rpm) << kt;
    before = now;
  }
}

// At rest the thrust is K_T sigma n^2 and the power K sigma n^3: T = T_s sigma (P / (P_max sigma))^(2/3).
TEST(Propeller, StaticThrustInThinAirFollowsTheCoefficients) {
  const Engine e;
  const double sigma = 0.7;
  const double p_w = e.p.max_power_kw * 1000.0 * (1.132 * sigma - 0.132);  // Gagg-Ferrar
  const PropellerPoint thin = propeller_at(e.p, e.c, 1.0, 0.0, sigma * kRho0);
  EXPECT_NEAR(thin.power_w, p_w, 1e-6);
  EXPECT_NEAR(thin.thrust_n,
              e.p.static_thrust_n * sigma * std::cbrt(std::pow(p_w / (e.p.max_power_kw * 1000.0 * sigma), 2.0)), 1e-6);
}

TEST(Propeller, ClosedThrottleIdlesAndAGliderHasNone) {
  const Engine e;
  EXPECT_NEAR(propeller_at(e.p, e.c, 0.0, 0.0, kRho0).rpm, e.profile.rpm_idle, 1e-6);
  EXPECT_NEAR(propeller_at(e.p, e.c, -3.0, 0.0, kRho0).rpm, e.profile.rpm_idle, 1e-6);  // clamped
  EngineConstants glider = e.c;
  glider.has_engine = false;
  const PropellerPoint none = propeller_at(e.p, glider, 1.0, 30.0, kRho0);
  EXPECT_EQ(none.thrust_n, 0.0);
  EXPECT_EQ(none.rpm, 0.0);
}

std::shared_ptr<const Trajectory> standard_rate_360() {
  TableReadResult table = read_table_file(test::flight_path("standard-rate-360.csv"));
  EXPECT_TRUE(table.plan);
  return std::make_shared<const Trajectory>(*table.plan, default_aircraft_profile(), SimOptions{});
}

// The take-off roll is the table's 0 .. 30 s: 0 to 120 km/h on the runway.
TEST(Propeller, TakeOffRollReadsTheStaticRpmFromTheFirstSecondAndClimbsWithSpeed) {
  const auto traj = standard_rate_360();
  RealInstruments real(traj, FlightEnvironment{}, traj->profile().instrument_params, InstrumentMode::Real);
  double before = 0.0;
  for (double t = 1.0; t <= 29.0; t += 1.0) {
    const double rpm = real.readings_at(t).rpm_ind;
    EXPECT_GE(rpm, 2200.0) << t;  // the trainer's full-throttle static RPM (C172P POH: 2300-2420)
    EXPECT_LE(rpm, traj->profile().rpm_max) << t;
    if (t > 1.0) {
      EXPECT_GT(rpm, before) << t;
    }
    before = rpm;
  }
  EXPECT_LE(real.readings_at(1.0).rpm_ind, 2400.0);
}

// The propeller speed whose absorption is p_w: n^3 - b v n^2 = p_w / (K sigma), by bisection.
double rpm_absorbing(double p_w, double v, double sigma, double k, double b) {
  double lo = b * v, hi = b * v + 1000.0;
  for (int i = 0; i < 200; ++i) {
    const double n = 0.5 * (lo + hi);
    (n * n * (n - b * v) * k * sigma < p_w ? lo : hi) = n;
  }
  return 60.0 * 0.5 * (lo + hi);
}

// Yesterday's RPM of a steady straight flight at this state: power from the drag polar and
// the climb, held between idle and Gagg-Ferrar's power available.
double power_based_rpm(const FlightState& s, const AircraftProfile& profile) {
  const RealInstrumentParams& p = profile.instrument_params;
  const double rho = isa_at(s.position.z).density_kgm3, sigma = rho / kRho0, v = s.tas_mps;
  const double qs = 0.5 * rho * v * v * p.wing_area_m2;
  const double cl = p.mass_kg * kG * (s.v_hor_mps / v) / qs;  // lift = weight x cos(path angle)
  const double drag = qs * (p.cd0 + p.induced_drag_k * cl * cl);
  const double n_s = p.static_rpm_full_power / 60.0, n_m = profile.rpm_max / 60.0;
  const double k = p.max_power_kw * 1000.0 / (n_s * n_s * n_s);
  const double b = (n_m - n_s * n_s * n_s / (n_m * n_m)) / (p.full_power_rpm_max_speed_kt * kKt);
  const double idle = k * std::pow(profile.rpm_idle / 60.0, 3.0);
  const double available = p.max_power_kw * 1000.0 * (1.132 * sigma - 0.132);
  const double need = (drag * v + p.mass_kg * kG * s.v_vert_mps) / p.prop_efficiency;
  return rpm_absorbing(std::clamp(need, idle, available), v, sigma, k, b);
}

TEST(Propeller, ClimbAndCruiseRpmStayWithinThreePercentOfThePowerModel) {
  const auto traj = standard_rate_360();
  RealInstruments real(traj, FlightEnvironment{}, traj->profile().instrument_params, InstrumentMode::Real);
  // The steady climb (maneuver 3, 90 .. 195 s) and straight and level (maneuver 5, 225 .. 285 s),
  // each well after the RPM's 1 s lag has settled.
  for (double t : {120.0, 150.0, 190.0, 250.0, 280.0}) {
    const FlightState s = traj->state_at(t);
    const double want = power_based_rpm(s, traj->profile());
    EXPECT_NEAR(real.readings_at(t).rpm_ind, want, 0.03 * want) << t;
  }
}

}  // namespace
}  // namespace gyropanel
