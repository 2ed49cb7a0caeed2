// The sampled flight: its grid, its agreement with the fast path, and the derived state.
#include "gyropanel/model/trajectory.hpp"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "gyropanel/model/instruments.hpp"
#include "support/plan_builders.hpp"

namespace gyropanel {
namespace {

using test::bundled_flight;
using test::make_plan;

AircraftProfile test_profile() {
  AircraftProfile p;
  p.name = "test";
  p.tanks = {{"left", 100, 80}, {"right", 100, 40}};
  p.burn_idle_kg_per_h = 10;
  p.burn_cruise_kg_per_h = 40;
  p.cruise_speed_kmh = 200;
  return p;
}

TEST(Trajectory, SamplesLieOnTheFixedStepGrid) {
  const Trajectory t(make_plan({{0, 0, 0, 0}, {100, 0, 0, 1}, {100, 10, 90, 2}}), test_profile(),
                     {50, Integrator::Euler});
  ASSERT_EQ(t.samples().size(), 2u * 50 + 1);
  EXPECT_DOUBLE_EQ(t.samples()[50].t_s, 60.0);
  EXPECT_DOUBLE_EQ(t.samples()[75].t_s, 60.0 + 60.0);
  EXPECT_DOUBLE_EQ(t.samples().back().t_s, 180.0);
  EXPECT_DOUBLE_EQ(t.duration_s(), 180.0);
  EXPECT_DOUBLE_EQ(t.start_time_s(2), 60.0);
  EXPECT_DOUBLE_EQ(t.start_time_s(3), 180.0);
  EXPECT_EQ(t.summary().steps, 100);
}

TEST(Trajectory, AgreesWithTheFastFinalPositionForEveryScheme) {
  for (const char* name : test::kAllFlights) {
    const FlightPlan plan = bundled_flight(name);
    ASSERT_GT(plan.maneuver_count(), 0) << name;
    for (Integrator s : {Integrator::Euler, Integrator::Rk4, Integrator::Exact}) {
      const SimOptions o{500, s};
      const Trajectory t(plan, test_profile(), o);
      const FinalPosition fast = integrate_final(plan, o);
      const double tol = 1e-9 * fast.path_length_m;
      EXPECT_NEAR(t.summary().final_position.x, fast.position.x, tol) << name;
      EXPECT_NEAR(t.summary().final_position.y, fast.position.y, tol) << name;
      EXPECT_NEAR(t.summary().final_position.z, fast.position.z, tol) << name;
      EXPECT_NEAR(t.summary().path_length_m, fast.path_length_m, tol) << name;
      // The stepped summary walks the very loop the trajectory does; summarize_flight (for
      // Euler the closed form, tested in euler_summary_test.cpp) agrees to rounding.
      const FlightSummary streamed = summarize_flight_stepped(plan, test_profile(), o);
      EXPECT_DOUBLE_EQ(streamed.final_position.x, t.summary().final_position.x);
      EXPECT_DOUBLE_EQ(streamed.fuel_used_kg, t.summary().fuel_used_kg);
      EXPECT_DOUBLE_EQ(streamed.extents.y_min_m, t.summary().extents.y_min_m);
      const FlightSummary summary = summarize_flight(plan, test_profile(), o);
      EXPECT_NEAR(summary.final_position.x, t.summary().final_position.x, tol) << name;
      EXPECT_NEAR(summary.fuel_used_kg, t.summary().fuel_used_kg, 1e-9 * t.summary().fuel_used_kg) << name;
      EXPECT_NEAR(summary.extents.y_min_m, t.summary().extents.y_min_m, tol) << name;
    }
  }
}

TEST(Trajectory, ExtentsBoundEverySample) {
  const Trajectory t(bundled_flight("flight3.csv"), test_profile(), {200, Integrator::Euler});
  const Extents& e = t.summary().extents;
  for (const Sample& s : t.samples()) {
    EXPECT_GE(s.position.x, e.x_min_m);
    EXPECT_LE(s.position.x, e.x_max_m);
    EXPECT_GE(s.position.y, e.y_min_m);
    EXPECT_LE(s.position.y, e.y_max_m);
  }
  // Flight 3 flies south of its start and back north past it (the seed's Figure 13c).
  EXPECT_LT(e.x_min_m, -1000.0);
  EXPECT_GT(e.x_max_m, 1000.0);
}

TEST(Trajectory, PathLengthNeverShrinksAndIsAtLeastTheDisplacement) {
  const Trajectory t(bundled_flight("flight1.csv"), test_profile(), {100, Integrator::Euler});
  for (std::size_t i = 1; i < t.samples().size(); ++i)
    ASSERT_GE(t.samples()[i].path_length_m, t.samples()[i - 1].path_length_m);
  const Vec3& f = t.summary().final_position;
  EXPECT_GE(t.summary().path_length_m, std::sqrt(f.x * f.x + f.y * f.y + f.z * f.z));
}

TEST(Trajectory, StateAtASampleTimeIsThatSample) {
  const Trajectory t(bundled_flight("flight2.csv"), test_profile(), {100, Integrator::Euler});
  const Sample& s = t.samples()[321];
  const FlightState st = t.state_at(s.t_s);
  EXPECT_DOUBLE_EQ(st.position.x, s.position.x);
  EXPECT_DOUBLE_EQ(st.position.y, s.position.y);
  EXPECT_DOUBLE_EQ(st.path_length_m, s.path_length_m);
  // Half way between two samples: the mean of the two.
  const Sample& a = t.samples()[400];
  const Sample& b = t.samples()[401];
  const FlightState mid = t.state_at(0.5 * (a.t_s + b.t_s));
  EXPECT_NEAR(mid.position.x, 0.5 * (a.position.x + b.position.x), 1e-6);
}

TEST(Trajectory, StateIsClampedToTheFlight) {
  const Trajectory t(bundled_flight("flight1.csv"), test_profile(), {10, Integrator::Exact});
  EXPECT_DOUBLE_EQ(t.state_at(-5).t_s, 0.0);
  EXPECT_DOUBLE_EQ(t.state_at(1e12).t_s, t.duration_s());
  EXPECT_DOUBLE_EQ(t.state_at(std::nan("")).t_s, 0.0);
  EXPECT_EQ(t.state_at(1e12).maneuver, 7);
}

TEST(Trajectory, CoordinatedStandardRateTurnAt100Knots) {
  // Reference: 100 kt at 3 deg/s needs about 15.4 deg of bank, and the ball stays centred.
  const double v_kmh = 100 * 1.852;
  const Trajectory t(make_plan({{v_kmh, 0, 0, 0}, {v_kmh, 0, 360, 2}}), test_profile(), {100, Integrator::Exact});
  const FlightState s = t.state_at(60);
  EXPECT_NEAR(s.turn_rate_dps, 3.0, 1e-12);
  EXPECT_NEAR(s.roll_deg, 15.4, 0.1);
  EXPECT_NEAR(s.lateral_accel_mps2, 0.0, 1e-9);
  EXPECT_GT(s.normal_accel_mps2, isa::kG0_mps2);  // load factor above 1 in a turn
  // A left turn banks left.
  const Trajectory left(make_plan({{v_kmh, 0, 0, 0}, {v_kmh, 0, -360, 2}}), test_profile(), {100, Integrator::Exact});
  EXPECT_NEAR(left.state_at(60).roll_deg, -s.roll_deg, 1e-9);
}

TEST(Trajectory, TableRollOverridesTheCoordinatedBankAndMovesTheBall) {
  FlightPlan plan = make_plan({{180, 0, 0, 0}, {180, 0, 360, 2}});
  plan.has_roll = true;
  plan.maneuvers[0].roll_deg = 45.0;  // far steeper than the ~27 deg a coordinated turn needs
  plan.maneuvers[1].roll_deg = 45.0;
  const Trajectory t(plan, test_profile(), {10, Integrator::Exact});
  const FlightState s = t.state_at(30);
  EXPECT_DOUBLE_EQ(s.roll_deg, 45.0);
  EXPECT_LT(s.lateral_accel_mps2, 0.0);  // slipping: the ball falls to the inside (right)
}

TEST(Trajectory, PitchIsTheFlightPathAngleWithoutAPitchColumn) {
  const Trajectory t(make_plan({{100, 100, 0, 0}, {100, 100, 0, 1}}), test_profile(), {10, Integrator::Euler});
  EXPECT_NEAR(t.state_at(30).pitch_deg, 45.0, 1e-12);
  EXPECT_NEAR(t.state_at(30).tas_mps, std::sqrt(2.0) * units::kmh_to_mps(100), 1e-12);
}

TEST(Trajectory, FuelBurnMatchesTheClosedFormAndDrainsTanksProportionally) {
  // Constant 200 km/h (the cruise speed) for one hour burns exactly the cruise rate.
  AircraftProfile p = test_profile();
  const Trajectory t(make_plan({{200, 0, 0, 0}, {200, 0, 0, 60}}), p, {1000, Integrator::Euler});
  EXPECT_NEAR(t.summary().fuel_used_kg, 40.0, 1e-9);
  // Accelerating from rest to cruise over an hour: idle + (cruise - idle) * mean((t/T)^2) = 10 + 30/3.
  const Trajectory ramp(make_plan({{0, 0, 0, 0}, {200, 0, 0, 60}}), p, {10, Integrator::Exact});
  EXPECT_NEAR(ramp.summary().fuel_used_kg, 20.0, 1e-9);
  const FlightState end = t.state_at(3600);
  ASSERT_EQ(end.tank_count, 2);
  EXPECT_NEAR(end.fuel_kg[0] + end.fuel_kg[1], 120.0 - 40.0, 1e-9);
  EXPECT_NEAR(end.fuel_kg[0] / end.fuel_kg[1], 2.0, 1e-12);  // 80:40 stays 2:1
}

TEST(Trajectory, RpmFollowsSpeedBetweenIdleAndMax) {
  AircraftProfile p = test_profile();
  p.rpm_idle = 700;
  p.rpm_max = 2700;
  p.rpm_full_speed_kmh = 250;
  const Trajectory t(make_plan({{0, 0, 0, 0}, {125, 0, 0, 1}, {300, 0, 0, 1}}), p, {10, Integrator::Euler});
  EXPECT_DOUBLE_EQ(t.state_at(0).rpm, 700);
  EXPECT_NEAR(t.state_at(60).rpm, 1700, 1e-9);
  EXPECT_DOUBLE_EQ(t.state_at(120).rpm, 2700);  // held at max above full speed
}

TEST(Trajectory, AtmosphereAndMachFollowAltitude) {
  const Trajectory t(bundled_flight("climb-3000m.csv"), test_profile(), {100, Integrator::Exact});
  const FlightState top = t.state_at(t.duration_s());
  EXPECT_NEAR(top.position.z, 3000, 1e-6);
  EXPECT_NEAR(top.air.temperature_k, 288.15 - 6.5 * 3.0, 1e-6);
  EXPECT_NEAR(top.mach, top.tas_mps / top.air.speed_of_sound_mps, 1e-12);
}

TEST(Trajectory, SummaryGivesEachManeuversConstantAcceleration) {
  const Trajectory t(make_plan({{0, 0, 0, 0}, {120, 60, 0, 1}}), test_profile(), {10, Integrator::Euler});
  ASSERT_EQ(t.summary().accelerations.size(), 1u);
  EXPECT_NEAR(t.summary().accelerations[0].a_x_mps2, units::kmh_to_mps(120) / 60, 1e-12);
  EXPECT_NEAR(t.summary().accelerations[0].a_y_mps2, 0.0, 1e-12);
  EXPECT_NEAR(t.summary().accelerations[0].a_z_mps2, units::kmh_to_mps(60) / 60, 1e-12);
}

}  // namespace
}  // namespace gyropanel

namespace gyropanel {
namespace {

// The kept samples are bounded, and a thinned trajectory's states are the full grid's, bit
// for bit, at any time: on the grid, between its points and at the maneuver boundaries.
TEST(TrajectoryMemory, AThinnedGridGivesTheFullGridsStatesBitForBit) {
  for (const Integrator integrator : {Integrator::Euler, Integrator::Rk4, Integrator::Exact}) {
    FlightPlan plan = test::bundled_flight("flight1.csv");
    SimOptions options;
    options.steps_per_maneuver = 1000;
    options.integrator = integrator;
    const Trajectory full(plan, default_aircraft_profile(), options, 1'000'000'000);
    const Trajectory thin(plan, default_aircraft_profile(), options, 1000);
    ASSERT_EQ(full.sample_stride(), 1);
    ASSERT_EQ(thin.sample_stride(), 7);
    EXPECT_LE(thin.samples().size(), 1000u + 7u);
    EXPECT_EQ(full.samples().size(), 7001u);
    std::vector<double> times{0.0, full.duration_s()};
    for (int m = 1; m <= plan.maneuver_count() + 1; ++m) times.push_back(full.start_time_s(m));
    for (std::size_t i = 0; i < full.samples().size(); i += 37) times.push_back(full.samples()[i].t_s);
    for (double t = 0.3; t < full.duration_s(); t += 7.77) times.push_back(t);
    for (double t : times) {
      const FlightState a = full.state_at(t), b = thin.state_at(t);
      ASSERT_EQ(a.position.x, b.position.x) << integrator_name(integrator) << " t = " << t;
      ASSERT_EQ(a.position.y, b.position.y) << t;
      ASSERT_EQ(a.position.z, b.position.z) << t;
      ASSERT_EQ(a.path_length_m, b.path_length_m) << t;
      ASSERT_EQ(a.fuel_used_kg, b.fuel_used_kg) << t;
    }
    EXPECT_EQ(thin.summary().final_position.x, full.summary().final_position.x);
    EXPECT_LT(thin.memory_bytes() * 5, full.memory_bytes());
  }
}

// With every point kept, the state is the plain interpolation between the two samples around
// t (the first at or after t and the one before), as a reader of samples() would compute it.
TEST(TrajectoryMemory, AFullGridInterpolatesBetweenTheSamplesAroundT) {
  const Trajectory t(test::bundled_flight("flight3.csv"), default_aircraft_profile(), SimOptions{500});
  ASSERT_EQ(t.sample_stride(), 1);
  const auto& samples = t.samples();
  for (double time = 0.0; time <= t.duration_s(); time += 3.1) {
    auto it =
        std::lower_bound(samples.begin(), samples.end(), time, [](const Sample& a, double x) { return a.t_s < x; });
    Vec3 want = it->position;
    if (it != samples.begin()) {
      if (it == samples.end()) --it;
      const Sample &a = *(it - 1), &b = *it;
      const double f = std::clamp((time - a.t_s) / (b.t_s - a.t_s), 0.0, 1.0);
      want = {a.position.x + (b.position.x - a.position.x) * f, a.position.y + (b.position.y - a.position.y) * f,
              a.position.z + (b.position.z - a.position.z) * f};
    }
    const Vec3 got = t.state_at(time).position;
    ASSERT_EQ(got.x, want.x) << time;
    ASSERT_EQ(got.y, want.y) << time;
    ASSERT_EQ(got.z, want.z) << time;
  }
}

TEST(TrajectoryMemory, TheKeptPointsIncludeEveryManeuversEnd) {
  const FlightPlan plan = test::bundled_flight("flight2.csv");
  SimOptions options;
  options.steps_per_maneuver = 999;  // not a multiple of the stride
  const Trajectory thin(plan, default_aircraft_profile(), options, 500);
  for (int m = 2; m <= plan.maneuver_count() + 1; ++m) {
    const double end = thin.start_time_s(m);
    const bool kept =
        std::any_of(thin.samples().begin(), thin.samples().end(), [&](const Sample& s) { return s.t_s == end; });
    EXPECT_TRUE(kept) << "end of maneuver " << m - 1;
  }
}

}  // namespace
}  // namespace gyropanel
