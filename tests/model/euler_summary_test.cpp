// The Euler summary without stepping (summarize_euler_closed_form) against the stepped walk
// over the same grid: final position, path, extents (visited at the axis' turning steps), fuel.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "gyropanel/model/aircraft_profile.hpp"
#include "gyropanel/model/trajectory.hpp"
#include "support/plan_builders.hpp"

namespace gyropanel {
namespace {

void expect_same_summary(const FlightSummary& closed, const FlightSummary& stepped, const std::string& what) {
  const double scale = std::max(1.0, stepped.path_length_m);
  const double tol = 1e-9 * scale;
  EXPECT_NEAR(closed.final_position.x, stepped.final_position.x, tol) << what;
  EXPECT_NEAR(closed.final_position.y, stepped.final_position.y, tol) << what;
  EXPECT_NEAR(closed.final_position.z, stepped.final_position.z, tol) << what;
  EXPECT_NEAR(closed.path_length_m, stepped.path_length_m, tol) << what;
  const Extents &a = closed.extents, &b = stepped.extents;
  EXPECT_NEAR(a.x_min_m, b.x_min_m, tol) << what;
  EXPECT_NEAR(a.x_max_m, b.x_max_m, tol) << what;
  EXPECT_NEAR(a.y_min_m, b.y_min_m, tol) << what;
  EXPECT_NEAR(a.y_max_m, b.y_max_m, tol) << what;
  EXPECT_NEAR(a.z_min_m, b.z_min_m, tol) << what;
  EXPECT_NEAR(a.z_max_m, b.z_max_m, tol) << what;
  EXPECT_NEAR(closed.fuel_used_kg, stepped.fuel_used_kg, 1e-9 * std::max(1.0, stepped.fuel_used_kg)) << what;
  EXPECT_NEAR(closed.duration_s, stepped.duration_s, 1e-9 * stepped.duration_s) << what;
  EXPECT_EQ(closed.steps, stepped.steps) << what;
  ASSERT_EQ(closed.accelerations.size(), stepped.accelerations.size()) << what;
  for (std::size_t i = 0; i < closed.accelerations.size(); ++i) {
    EXPECT_EQ(closed.accelerations[i].a_x_mps2, stepped.accelerations[i].a_x_mps2) << what;
    EXPECT_EQ(closed.accelerations[i].a_z_mps2, stepped.accelerations[i].a_z_mps2) << what;
  }
}

void compare(const FlightPlan& plan, int n, const std::string& what) {
  const AircraftProfile profile = default_aircraft_profile();
  const auto closed = summarize_euler_closed_form(plan, profile, n);
  ASSERT_TRUE(closed) << what;
  expect_same_summary(*closed, summarize_flight_stepped(plan, profile, {n, Integrator::Euler}),
                      what + ", n = " + std::to_string(n));
}

TEST(EulerSummary, EqualsTheSteppedWalkOnEveryShippedFlight) {
  for (const char* name : test::kAllFlights)
    for (int n : {1, 2, 3, 7, 64, 100, 1000, 10000, 100000}) compare(test::bundled_flight(name), n, name);
}

TEST(EulerSummary, ExtremesInsideAManeuverAreFound) {
  // Turns through north, south, east and west (x and y turn round inside the maneuver), a
  // climb that becomes a descent (z turns round), a stop, and many turns in one maneuver.
  const FlightPlan plan = test::make_plan({{0, 0, 0, 0},
                                           {200, 300, 45, 3},
                                           {180, -400, 400, 4},
                                           {0, 100, 400, 1},
                                           {150, 0, -3200, 10},
                                           {150, 0, -3180, 0.5}});
  for (int n : {1, 5, 17, 333, 4096, 50000}) compare(plan, n, "inline turns");
}

TEST(EulerSummary, TheDefaultCallIsTheClosedFormForEulerAndSteppedOtherwise) {
  const FlightPlan plan = test::bundled_flight("flight2.csv");
  const AircraftProfile profile = default_aircraft_profile();
  const FlightSummary euler = summarize_flight(plan, profile, {5000, Integrator::Euler});
  const FlightSummary closed = *summarize_euler_closed_form(plan, profile, 5000);
  EXPECT_EQ(euler.final_position.x, closed.final_position.x);
  EXPECT_EQ(euler.extents.y_max_m, closed.extents.y_max_m);
  const FlightSummary rk4 = summarize_flight(plan, profile, {500, Integrator::Rk4});
  const FlightSummary rk4_stepped = summarize_flight_stepped(plan, profile, {500, Integrator::Rk4});
  EXPECT_EQ(rk4.final_position.x, rk4_stepped.final_position.x);
  EXPECT_EQ(rk4.extents.x_max_m, rk4_stepped.extents.x_max_m);
}

// Beyond what stepping can do: at n = 10^9 every figure sits where first-order convergence
// puts it, S(n) = S* + C/n: its distance from S(10^6) is a ninth of S(10^6) - S(10^5)'s.
TEST(EulerSummary, AtOneBillionStepsTheFiguresFollowTheFirstOrderLaw) {
  const AircraftProfile profile = default_aircraft_profile();
  for (const char* name : test::kSeedFlights) {
    const FlightPlan plan = test::bundled_flight(name);
    const FlightSummary s5 = summarize_flight_stepped(plan, profile, {100000, Integrator::Euler});
    const FlightSummary s6 = *summarize_euler_closed_form(plan, profile, 1000000);
    const FlightSummary s9 = *summarize_euler_closed_form(plan, profile, 1000000000);
    const auto check = [&](double a5, double a6, double a9, const char* what) {
      const double step = std::fabs(a6 - a5);
      // C/n with C from the two runs: S(1e9) - S(1e6) = (1e-9 - 1e-6) / (1e-6 - 1e-5) (S(1e6) - S(1e5)).
      const double predicted = (a6 - a5) * (1e-9 - 1e-6) / (1e-6 - 1e-5);
      EXPECT_NEAR(a9 - a6, predicted, 0.02 * step + 1e-9 * std::max(1.0, std::fabs(a6))) << name << " " << what;
    };
    check(s5.final_position.x, s6.final_position.x, s9.final_position.x, "x");
    check(s5.final_position.y, s6.final_position.y, s9.final_position.y, "y");
    check(s5.path_length_m, s6.path_length_m, s9.path_length_m, "path");
    check(s5.extents.x_max_m, s6.extents.x_max_m, s9.extents.x_max_m, "x max");
    check(s5.extents.y_min_m, s6.extents.y_min_m, s9.extents.y_min_m, "y min");
    check(s5.fuel_used_kg, s6.fuel_used_kg, s9.fuel_used_kg, "fuel");
  }
}

}  // namespace
}  // namespace gyropanel
