// Step convergence of the schemes against the closed form, on every shipped flight, and the
// fast Euler kernel against the plain one-sin-and-cos-per-step loop.
#include "gyropanel/model/kinematics.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "support/plan_builders.hpp"

namespace gyropanel {
namespace {

using test::bundled_flight;
using test::make_plan;

double error_m(const FinalPosition& a, const FinalPosition& b) {
  return std::hypot(a.position.x - b.position.x, a.position.y - b.position.y, a.position.z - b.position.z);
}

FinalPosition exact_final(const FlightPlan& plan) { return integrate_final(plan, {1, Integrator::Exact}); }

double observed_order(const FlightPlan& plan, Integrator scheme, int n1, int n2) {
  const FinalPosition exact = exact_final(plan);
  const double e1 = error_m(integrate_final(plan, {n1, scheme}), exact);
  const double e2 = error_m(integrate_final(plan, {n2, scheme}), exact);
  return std::log(e1 / e2) / std::log(double(n2) / n1);
}

class ShippedFlight : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedFlight, EulerIsFirstOrder) {
  const FlightPlan plan = bundled_flight(GetParam());
  ASSERT_GT(plan.maneuver_count(), 0);
  // Error falls about tenfold per tenfold n_p.
  EXPECT_NEAR(observed_order(plan, Integrator::Euler, 100, 1000), 1.0, 0.05);
  EXPECT_NEAR(observed_order(plan, Integrator::Euler, 1000, 10000), 1.0, 0.02);
}

class SeedFlight : public ::testing::TestWithParam<const char*> {};

// On the seed's flights every maneuver turns or accelerates, so no maneuver is integrated
// exactly and the errors of different maneuvers do not cancel by accident at small n_p.
TEST_P(SeedFlight, Rk4IsFourthOrder) {
  const FlightPlan plan = bundled_flight(GetParam());
  ASSERT_GT(plan.maneuver_count(), 0);
  EXPECT_NEAR(observed_order(plan, Integrator::Rk4, 4, 8), 4.0, 0.15);
  EXPECT_NEAR(observed_order(plan, Integrator::Rk4, 8, 16), 4.0, 0.1);
}

TEST_P(ShippedFlight, ExactDoesNotDependOnTheStepCount) {
  const FlightPlan plan = bundled_flight(GetParam());
  ASSERT_GT(plan.maneuver_count(), 0);
  const FinalPosition one = exact_final(plan);
  const FinalPosition many = integrate_final_direct(plan, {1000, Integrator::Exact});
  EXPECT_LT(error_m(one, many), 1e-9 * one.path_length_m);
  EXPECT_NEAR(one.path_length_m, many.path_length_m, 1e-9 * one.path_length_m);
}

TEST_P(ShippedFlight, FastEulerAgreesWithTheDirectFormula) {
  const FlightPlan plan = bundled_flight(GetParam());
  ASSERT_GT(plan.maneuver_count(), 0);
  // Step counts below, at and around the kernel's block size, and the seed's 10 000; both the
  // closed form (integrate_final) and the blocked kernel (integrate_final_stepped).
  for (int n : {1, 2, 7, 63, 64, 65, 129, 1000, 10000}) {
    const FinalPosition direct = integrate_final_direct(plan, {n, Integrator::Euler});
    const double scale = direct.path_length_m;
    for (const FinalPosition& fast :
         {integrate_final(plan, {n, Integrator::Euler}), integrate_final_stepped(plan, {n, Integrator::Euler})}) {
      EXPECT_NEAR(fast.position.x, direct.position.x, 1e-9 * scale) << "n = " << n;
      EXPECT_NEAR(fast.position.y, direct.position.y, 1e-9 * scale) << "n = " << n;
      EXPECT_NEAR(fast.position.z, direct.position.z, 1e-9 * scale) << "n = " << n;
      EXPECT_NEAR(fast.path_length_m, direct.path_length_m, 1e-9 * scale) << "n = " << n;
    }
  }
}

TEST_P(ShippedFlight, Rk4FastAndDirectAreTheSameLoop) {
  const FlightPlan plan = bundled_flight(GetParam());
  const FinalPosition a = integrate_final(plan, {37, Integrator::Rk4});
  const FinalPosition b = integrate_final_direct(plan, {37, Integrator::Rk4});
  EXPECT_DOUBLE_EQ(a.position.x, b.position.x);
  EXPECT_DOUBLE_EQ(a.path_length_m, b.path_length_m);
}

std::string flight_test_name(const ::testing::TestParamInfo<const char*>& info) {
  std::string name = info.param;
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}
INSTANTIATE_TEST_SUITE_P(Flights, ShippedFlight, ::testing::ValuesIn(test::kAllFlights), flight_test_name);
INSTANTIATE_TEST_SUITE_P(Flights, SeedFlight, ::testing::ValuesIn(test::kSeedFlights), flight_test_name);

TEST(Kinematics, Rk4IsFourthOrderInATurn) {
  // Accelerating, climbing 360-degree turn: cos and sin of a linear heading are no polynomial.
  const FlightPlan plan = make_plan({{150, 0, 0, 0}, {200, 10, 360, 2}});
  EXPECT_NEAR(observed_order(plan, Integrator::Rk4, 8, 16), 4.0, 0.05);
  EXPECT_NEAR(observed_order(plan, Integrator::Rk4, 16, 32), 4.0, 0.02);
}

TEST(Kinematics, EulerUsesTheEndOfEachStep) {
  // One step of an acceleration from 0 to 100 km/h over 1 min: Euler takes the end speed.
  const FlightPlan plan = make_plan({{0, 0, 0, 0}, {100, 0, 0, 1}});
  const FinalPosition r = integrate_final(plan, {1, Integrator::Euler});
  EXPECT_NEAR(r.position.x, units::kmh_to_mps(100) * 60, 1e-9);
  // Exact: the mean speed.
  EXPECT_NEAR(exact_final(plan).position.x, units::kmh_to_mps(50) * 60, 1e-9);
}

TEST(Kinematics, SeedHeadingConventionTurnsLeftFromMinus180ToMinus360) {
  // Decreasing heading turns counter-clockwise: from south through -270 (= east) to north,
  // so the path lies east of the start (y > 0). Increasing it would go through west.
  const FinalPosition left = exact_final(make_plan({{100, 0, -180, 0}, {100, 0, -360, 2}}));
  EXPECT_GT(left.position.y, 1000.0);
  EXPECT_NEAR(left.position.x, 0.0, 1e-6);
  const FinalPosition right = exact_final(make_plan({{100, 0, -180, 0}, {100, 0, 0, 2}}));
  EXPECT_LT(right.position.y, -1000.0);
}

TEST(Kinematics, HeadingsDifferingBy360AreTheSameDirection) {
  const FlightPlan a = make_plan({{100, 5, 10, 0}, {120, 2, 10, 3}});
  const FlightPlan b = make_plan({{100, 5, 370, 0}, {120, 2, 370, 3}});
  for (Integrator s : {Integrator::Euler, Integrator::Rk4, Integrator::Exact}) {
    EXPECT_LT(error_m(integrate_final(a, {100, s}), integrate_final(b, {100, s})), 1e-9);
  }
}

TEST(Kinematics, MirroredHeadingsMirrorTheFlight) {
  const FlightPlan plan = bundled_flight("flight1.csv");
  FlightPlan mirrored = plan;
  for (Maneuver& m : mirrored.maneuvers) m.heading_deg = -m.heading_deg;
  for (Integrator s : {Integrator::Euler, Integrator::Rk4, Integrator::Exact}) {
    const FinalPosition a = integrate_final(plan, {500, s});
    const FinalPosition b = integrate_final(mirrored, {500, s});
    EXPECT_NEAR(a.position.x, b.position.x, 1e-8);
    EXPECT_NEAR(a.position.y, -b.position.y, 1e-8);
    EXPECT_NEAR(a.position.z, b.position.z, 1e-8);
  }
}

TEST(Kinematics, ClimbFlightEndsAtExactly3000m) {
  const FlightPlan plan = bundled_flight("climb-3000m.csv");
  ASSERT_GT(plan.maneuver_count(), 0);
  EXPECT_NEAR(exact_final(plan).position.z, 3000.0, 1e-9);
  // Simpson is exact for a linear vertical speed.
  EXPECT_NEAR(integrate_final(plan, {3, Integrator::Rk4}).position.z, 3000.0, 1e-9);
}

TEST(Kinematics, ProfileAtInterpolatesWithinTheManeuver) {
  const FlightPlan plan = make_plan({{0, 0, -5, 0}, {100, 0, -5, 2.5}, {120, 27.5, -45, 2.35}});
  const ProfilePoint start = profile_at(plan, 0.0);
  EXPECT_EQ(start.maneuver, 0);
  EXPECT_DOUBLE_EQ(start.heading_deg, -5);
  const ProfilePoint mid = profile_at(plan, 150 + 0.5 * 141);
  EXPECT_EQ(mid.maneuver, 2);
  EXPECT_NEAR(units::mps_to_kmh(mid.v_hor_mps), 110, 1e-9);
  EXPECT_NEAR(mid.heading_deg, -25, 1e-9);
  EXPECT_NEAR(mid.heading_rate_dps, -40.0 / 141, 1e-12);
  // The instant maneuver 1 ends, maneuver 2 is in progress: its number and its rates (a
  // jump to maneuver 2 shows maneuver 2); the speeds and the heading are the same either way.
  const ProfilePoint boundary = profile_at(plan, 150);
  EXPECT_EQ(boundary.maneuver, 2);
  EXPECT_NEAR(boundary.heading_rate_dps, -40.0 / 141, 1e-12);
  EXPECT_NEAR(units::mps_to_kmh(boundary.v_hor_mps), 100, 1e-9);
  EXPECT_NEAR(boundary.heading_deg, -5, 1e-12);
  EXPECT_EQ(profile_at(plan, std::nextafter(150.0, 0.0)).maneuver, 1);
  EXPECT_EQ(profile_at(plan, 291).maneuver, 2);  // the last one runs to the end of the flight
  EXPECT_EQ(profile_at(plan, 1e9).maneuver, 2);  // clamped to the end
  EXPECT_NEAR(profile_at(plan, 1e9).heading_deg, -45, 1e-12);
}

TEST(Kinematics, ParsesIntegratorNames) {
  EXPECT_EQ(parse_integrator("euler"), Integrator::Euler);
  EXPECT_EQ(parse_integrator("rk4"), Integrator::Rk4);
  EXPECT_EQ(parse_integrator("exact"), Integrator::Exact);
  EXPECT_FALSE(parse_integrator("Euler").has_value());
  EXPECT_STREQ(integrator_name(Integrator::Rk4), "rk4");
}

}  // namespace
}  // namespace gyropanel
