// Wind: the setting and its errors, the layers, the closed-form drift against quadrature, the
// reference cases (the wind triangle, a wind from 270 pushing east, the trochoid of a turn)
// and the schemes' convergence to the exact ground path.
#include "gyropanel/model/wind.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "gyropanel/model/angles.hpp"
#include "gyropanel/model/flight_settings.hpp"
#include "gyropanel/model/kinematics.hpp"
#include "gyropanel/model/point_mass.hpp"
#include "gyropanel/model/table_reader.hpp"
#include "gyropanel/model/trajectory.hpp"
#include "gyropanel/model/units.hpp"
#include "support/plan_builders.hpp"
#include "support/test_constants.hpp"

namespace gyropanel {
namespace {

using test::kKt;

FlightPlan with_wind(FlightPlan plan, std::vector<WindLayer> wind) {
  plan.settings.environment.wind = std::move(wind);
  return plan;
}

TEST(Wind, ASpecReadsAsDirectionSpeedAndAltitude) {
  EXPECT_EQ(parse_wind_spec("270@10"), (WindLayer{270, 10, std::nullopt}));
  EXPECT_EQ(parse_wind_spec("90.5@12.25@3000"), (WindLayer{90.5, 12.25, 3000.0}));
  std::string why;
  EXPECT_FALSE(parse_wind_spec("270", &why));
  EXPECT_NE(why.find("FROM_DEG@KT"), std::string::npos);
  EXPECT_FALSE(parse_wind_spec("270@ten", &why));
  EXPECT_NE(why.find("'ten' is not a number"), std::string::npos);
  EXPECT_FALSE(parse_wind_spec("1@2@3@4", &why));
  EXPECT_EQ(wind_spec_text(WindLayer{270, 10, 3000.0}), "270@10@3000");
}

TEST(Wind, TheSettingLinesAreReadWrittenAndCheckedAtTheirColumn) {
  const std::string text =
      "#! wind = 270@10@1000\n"
      "#! wind = 300@25@5000\n"
      "v_hor_kmh,v_vert_kmh,heading_deg,duration_min\n0,0,0,0\n100,0,0,1\n";
  const TableReadResult r = read_table_text(text, "t.csv");
  ASSERT_TRUE(r.plan);
  EXPECT_TRUE(r.diagnostics.empty());
  EXPECT_EQ(r.plan->settings.environment.wind, (std::vector<WindLayer>{{270, 10, 1000.0}, {300, 25, 5000.0}}));
  EXPECT_EQ(format_setting_lines(r.plan->settings), "#! wind = 270@10@1000\n#! wind = 300@25@5000\n");

  const TableReadResult bad = read_table_text("#! qnh_hpa = 1000\n#!  wind = 270@300\n" + text.substr(44), "t.csv");
  ASSERT_FALSE(bad.diagnostics.empty());
  EXPECT_EQ(format_diagnostic(bad.diagnostics.front()), "t.csv:2:12: error: wind speed 300 kt is outside 0 .. 200 kt");
  const TableReadResult mixed = read_table_text("#! wind = 270@10\n" + text, "t.csv");
  ASSERT_FALSE(mixed.diagnostics.empty());
  EXPECT_NE(format_diagnostic(mixed.diagnostics.front()).find("t.csv:1:11: error: a wind without an altitude"),
            std::string::npos);
  const TableReadResult twice = read_table_text("#! wind = 10@10@1000\n" + text, "t.csv");
  ASSERT_FALSE(twice.diagnostics.empty());
  EXPECT_EQ(format_diagnostic(twice.diagnostics.front()), "t.csv:2:11: error: two wind layers at 1000 ft");
}

TEST(Wind, AnOverrideReplacesTheFilesWind) {
  FlightSettings file;
  file.environment.wind = {{270, 10, 1000.0}, {300, 20, 2000.0}};
  SettingsOverride o;
  EXPECT_EQ(o.applied_to(file), file);
  o.wind = std::vector<WindLayer>{{90, 5, std::nullopt}};
  EXPECT_EQ(o.applied_to(file).environment.wind, *o.wind);
}

TEST(Wind, AWindFrom270BlowsTowardTheEast) {
  const WindVector w = wind_vector(WindLayer{270, 10, std::nullopt});
  EXPECT_NEAR(w.north_mps, 0.0, 1e-12);
  EXPECT_NEAR(w.east_mps, 10 * kKt, 1e-12);
  EXPECT_NEAR(wind_from_deg(w), 270.0, 1e-9);
  EXPECT_NEAR(wind_speed_kt(w), 10.0, 1e-12);
  EXPECT_NEAR(wind_from_deg(wind_vector(WindLayer{0, 10, std::nullopt})), 0.0, 1e-9);

  // No horizontal airspeed once off the field (a vertical climb at 5 m/s, below the flying speed
  // on the ground until kOnGroundHeightM, 15 m, 3 s after the start): the aircraft drifts with
  // the air, east, for the other 597 s.
  const FlightPlan plan = with_wind(test::make_plan({{0, 18, 0, 0}, {0, 18, 0, 10}}), {{270, 10, std::nullopt}});
  for (Integrator scheme : {Integrator::Euler, Integrator::Rk4, Integrator::Exact}) {
    const Trajectory t(plan, AircraftProfile{}, SimOptions{6000, scheme});
    // Euler and RK4 may miss the lift-off by at most a step (0.1 s) of the wind's drift.
    const double tolerance_m = scheme == Integrator::Exact ? 1e-9 : 10 * kKt * 0.1 + 1e-9;
    EXPECT_NEAR(t.summary().final_position.y, 10 * kKt * 597.0, tolerance_m);
    EXPECT_NEAR(t.summary().final_position.x, 0.0, 1e-9);
  }
}

// Standing on the field the wheels hold the aircraft: 60 s still in a wind of 270/20, then a
// take-off roll to 150 km/h over 30 s, then a climb at 150 km/h. The wind carries it from the
// instant its airspeed reaches the flying speed, 35 kt = 64.82 km/h, 12.96 s into the roll.
TEST(Wind, AnAircraftStandingOnTheFieldDoesNotDrift) {
  const FlightPlan plan = with_wind(
      test::make_plan({{0, 0, 90, 0}, {0, 0, 90, 1}, {150, 0, 90, 0.5}, {150, 10, 90, 2}}), {{270, 20, std::nullopt}});
  const double w_mps = 20 * kKt, v_mps = 150 / 3.6;
  const double lift_off_s = 60.0 + 30.0 * (35 * kKt) / v_mps;
  const double air_east_m = v_mps * 30.0 / 2.0 + v_mps * 120.0;  // the roll and the climb, due east
  for (Integrator scheme : {Integrator::Euler, Integrator::Rk4, Integrator::Exact}) {
    const Trajectory t(plan, AircraftProfile{}, SimOptions{3000, scheme});
    for (double ts : {0.0, 10.0, 30.0, 59.0, 60.0}) {
      const FlightState s = t.state_at(ts);
      EXPECT_EQ(s.position.x, 0.0) << integrator_name(scheme) << " " << ts;
      EXPECT_EQ(s.position.y, 0.0) << integrator_name(scheme) << " " << ts;
      EXPECT_EQ(s.ground_speed_mps(), 0.0) << ts;
      EXPECT_NEAR(wind_speed_kt(s.wind), 20.0, 1e-12);  // the wind still blows past it
    }
    // Rolling below the flying speed the ground speed is the table's, along the heading.
    const FlightState rolling = t.state_at(66.0);
    EXPECT_NEAR(rolling.ground_speed_mps(), v_mps * 6.0 / 30.0, 1e-9);
    EXPECT_NEAR(rolling.track_deg(), 90.0, 1e-9);
    // In the air the ground's velocity is the air's plus the wind (a tailwind here).
    EXPECT_NEAR(t.state_at(150.0).ground_speed_mps(), v_mps + w_mps, 1e-9);
    EXPECT_NEAR(t.summary().final_position.x, 0.0, 1e-6);
    EXPECT_NEAR(integrate_final(plan, SimOptions{3000, scheme}).position.y, t.summary().final_position.y, 1e-6);
  }
  // The exact ground path is the air path plus the wind from the lift-off on; Euler and RK4
  // converge to it: each is off by its own error of the air path (the calm flight's) plus at
  // most one roll step's drift, where the lift-off falls inside a step.
  const FinalPosition exact = integrate_final(plan, SimOptions{1, Integrator::Exact});
  EXPECT_NEAR(exact.position.y, air_east_m + w_mps * (210.0 - lift_off_s), 1e-6);
  EXPECT_NEAR(Trajectory(plan, AircraftProfile{}, SimOptions{3000, Integrator::Exact}).summary().final_position.y,
              exact.position.y, 1e-6);
  const FlightPlan calm = with_wind(plan, {});
  const FinalPosition calm_exact = integrate_final(calm, SimOptions{1, Integrator::Exact});
  for (Integrator scheme : {Integrator::Euler, Integrator::Rk4}) {
    for (int n : {10, 100, 1000, 10000}) {
      const double air_error_m = distance_m(integrate_final(calm, SimOptions{n, scheme}).position, calm_exact.position);
      const double e = distance_m(integrate_final(plan, SimOptions{n, scheme}).position, exact.position);
      EXPECT_LE(e, air_error_m + w_mps * 30.0 / n + 1e-6) << integrator_name(scheme) << " " << n;
    }
  }
}

// The flying speed is the glider's 1 g stall speed at sea level, as wind.hpp says, and below
// the trainer's.
TEST(Wind, TheFlyingSpeedIsTheSlowestBundledStallSpeed) {
  const double rho0 = 1.225;
  EXPECT_NEAR(units::mps_to_kt(stall_speed_mps(point_mass_aircraft(*bundled_aircraft_profile("glider")), rho0)),
              units::mps_to_kt(kFlyingSpeedMps), 1.0);
  EXPECT_GT(stall_speed_mps(point_mass_aircraft(*bundled_aircraft_profile("trainer")), rho0), kFlyingSpeedMps);
}

// Landing on a field 12 m above the take-off's (within kOnGroundHeightM) or 300 m above it
// (level there), in a wind from 360 at 20 kt, across the track: flown east at 150 km/h, a climb
// to the field's height, 30 s slowing to a stop, level, then 120 s standing. The wind carries it
// until its speed falls below 35 kt and nowhere after, in every scheme.
TEST(Wind, ASlowLevelAircraftStandsOnItsFieldWhateverItsHeight) {
  const double w_mps = 20 * kKt, v_mps = 150 / 3.6, stop_s = 30.0 * (1.0 - 35 * kKt / v_mps);
  struct Field {
    FlightPlan plan;
    double climb_s;
  };
  const Field fields[] = {
      {test::make_plan({{150, 0, 90, 0}, {150, 3.6, 90, 0.2}, {150, 0, 90, 0.2}, {0, 0, 90, 0.5}, {0, 0, 90, 2}}),
       24.0},
      {test::make_plan({{150, 0, 90, 0}, {150, 36, 90, 0.5}, {150, 0, 90, 0.5}, {0, 0, 90, 0.5}, {0, 0, 90, 2}}),
       60.0}};
  for (const Field& f : fields) {
    const FlightPlan plan = with_wind(f.plan, {{360, 20, std::nullopt}});
    const double stands_s = f.climb_s + 30.0, air_s = f.climb_s + stop_s;
    const FinalPosition exact = integrate_final(plan, SimOptions{1, Integrator::Exact});
    EXPECT_NEAR(exact.position.x, -w_mps * air_s, 1e-6) << f.climb_s;
    EXPECT_NEAR(exact.position.y, v_mps * (f.climb_s + 15.0), 1e-6) << f.climb_s;
    for (Integrator scheme : {Integrator::Euler, Integrator::Rk4, Integrator::Exact}) {
      const Trajectory t(plan, AircraftProfile{}, SimOptions{3000, scheme});
      const Vec3 at_stop = t.state_at(stands_s).position;
      for (double ts : {stands_s + 1.0, stands_s + 60.0, stands_s + 120.0}) {
        EXPECT_EQ(distance_m(t.state_at(ts).position, at_stop), 0.0) << integrator_name(scheme) << " " << ts;
        EXPECT_EQ(t.state_at(ts).ground_speed_mps(), 0.0) << integrator_name(scheme) << " " << ts;
      }
      EXPECT_NEAR(t.state_at(stands_s).position.z, f.climb_s == 24.0 ? 12.0 : 300.0, 1e-6);
      // Off by at most one step's drift where the speed falls below 35 kt inside a step.
      EXPECT_NEAR(t.summary().final_position.x, exact.position.x, w_mps * 30.0 / 3000 + 1e-6)
          << integrator_name(scheme);
    }
  }
}

// Slow at height but climbing or descending, an aircraft is in the air (a stall, a vertical
// figure): climbing at 10 m/s to 450 m, slowing to 30 km/h (below 35 kt) while the climb turns
// into a 5 m/s descent, then descending at 30 km/h for 30 s. The wind carries it all 120 s.
TEST(Wind, ASlowRowThatClimbsOrDescendsAtHeightIsInTheAir) {
  const FlightPlan plan =
      with_wind(test::make_plan(
                    {{150, 0, 90, 0}, {150, 36, 90, 0.5}, {150, 36, 90, 0.5}, {30, -18, 90, 0.5}, {30, -18, 90, 0.5}}),
                {{360, 20, std::nullopt}});
  const double w_mps = 20 * kKt;
  for (Integrator scheme : {Integrator::Euler, Integrator::Rk4, Integrator::Exact}) {
    const Trajectory t(plan, AircraftProfile{}, SimOptions{1000, scheme});
    EXPECT_NEAR(t.summary().final_position.x, -w_mps * 120.0, 1e-6) << integrator_name(scheme);
    EXPECT_NEAR(integrate_final(plan, SimOptions{1000, scheme}).position.x, -w_mps * 120.0, 1e-6);
    EXPECT_NEAR(t.state_at(110.0).ground_north_mps, -w_mps, 1e-9) << integrator_name(scheme);
    if (scheme == Integrator::Exact) EXPECT_NEAR(t.state_at(110.0).position.z, 375.0 + 5.0 * 10.0, 1e-6);
  }
}

// A take-off whose row climbs from the start (0 to 150 km/h and 0 to 2 m/s over 30 s) rolls on
// its wheels until the flying speed, 12.96 s in and 5.6 m up, within kOnGroundHeightM.
TEST(Wind, ATakeOffThatClimbsFromTheStartRollsUntilTheFlyingSpeed) {
  const FlightPlan plan =
      with_wind(test::make_plan({{0, 0, 90, 0}, {150, 7.2, 90, 0.5}, {150, 7.2, 90, 2}}), {{360, 20, std::nullopt}});
  const double w_mps = 20 * kKt, lift_off_s = 30.0 * (35 * kKt) / (150 / 3.6);
  ASSERT_LT(0.5 * (2.0 / 30.0) * lift_off_s * lift_off_s, kOnGroundHeightM);
  for (Integrator scheme : {Integrator::Euler, Integrator::Rk4, Integrator::Exact}) {
    const Trajectory t(plan, AircraftProfile{}, SimOptions{3000, scheme});
    const double tolerance_m = scheme == Integrator::Exact ? 1e-6 : w_mps * 30.0 / 3000 + 1e-6;
    EXPECT_NEAR(t.summary().final_position.x, -w_mps * (150.0 - lift_off_s), tolerance_m) << integrator_name(scheme);
    EXPECT_NEAR(t.state_at(12.0).position.x, 0.0, 1e-9) << integrator_name(scheme);  // cos 90 deg, no wind
  }
}

// The spans in the air, against their roots by hand: standing at 300 m none; a slow climb from
// the field from 15 m on; a vertical figure at height (20 m/s up to 20 m/s down, no horizontal
// speed) all but the 0.1 s its climb rate is within 0.1 m/s of level.
TEST(Wind, TheSpansInTheAirAreTheRootsOfTheRule) {
  EXPECT_TRUE(spans_in_air(300.0, 0.0, 0.0, 0.0, 0.0, 60.0).empty());
  EXPECT_TRUE(spans_in_air(6.0, -0.5, 0.0, 10.0, 0.0, 10.0).empty());
  const std::vector<AirSpan> climb = spans_in_air(0.0, 2.0, 0.0, 10.0, 0.0, 20.0);
  ASSERT_EQ(climb.size(), 1u);
  EXPECT_NEAR(climb[0].start_s, 7.5, 1e-12);
  EXPECT_EQ(climb[0].end_s, 20.0);
  const std::vector<AirSpan> pivot = spans_in_air(1000.0, 20.0, -2.0, 0.0, 0.0, 20.0);
  ASSERT_EQ(pivot.size(), 2u);
  EXPECT_EQ(pivot[0].start_s, 0.0);
  EXPECT_NEAR(pivot[0].end_s, 9.95, 1e-12);
  EXPECT_NEAR(pivot[1].start_s, 10.05, 1e-12);
  EXPECT_EQ(pivot[1].end_s, 20.0);
  EXPECT_EQ(spans_in_air(300.0, -5.0, 0.0, 10.0, 0.0, 30.0).size(), 1u);  // a stall's descent
}

TEST(Wind, LayersAreInterpolatedAsVectorsAndConstantOutside) {
  // 1000 ft: from the north at 10 kt; 3000 ft: from the east at 10 kt; the field at 0 m.
  const WindField f({{90, 10, 3000.0}, {0, 10, 1000.0}}, 0.0);
  const auto at_ft = [&](double ft) { return f.at(units::ft_to_m(ft)); };
  EXPECT_NEAR(at_ft(0).north_mps, -10 * kKt, 1e-12);
  EXPECT_NEAR(at_ft(9000).east_mps, -10 * kKt, 1e-12);
  const WindVector mid = at_ft(2000);  // the vectors' mean: from the north-east at 10 / sqrt 2 kt
  EXPECT_NEAR(mid.north_mps, -5 * kKt, 1e-12);
  EXPECT_NEAR(mid.east_mps, -5 * kKt, 1e-12);
  EXPECT_NEAR(wind_from_deg(mid), 45.0, 1e-9);
  // Heights are above the field: a field at 1000 ft puts the 1000 ft layer at z = 0.
  const WindField high({{90, 10, 3000.0}, {0, 10, 1000.0}}, units::ft_to_m(1000));
  EXPECT_NEAR(high.at(units::ft_to_m(1000)).north_mps, mid.north_mps, 1e-12);
}

// The drift's closed form against a fine composite Simpson sum of the wind along the climb.
TEST(Wind, TheDriftAlongAClimbIsTheIntegralOfTheWind) {
  const WindField f({{0, 10, 1000.0}, {90, 30, 3000.0}, {200, 15, 4000.0}}, 100.0);
  struct Climb {
    double z0_m, v_mps, a_mps2, t_s;
  };
  for (const Climb c :
       {Climb{0, 5, 0, 300}, Climb{1500, -4, 0.02, 400}, Climb{200, 8, -0.03, 500}, Climb{1000, 0, 0, 60}}) {
    const WindDrift d = f.drift(c.z0_m, c.v_mps, c.a_mps2, c.t_s);
    const int n = 2'000'000;
    const double h = c.t_s / n;
    double north = 0.0, east = 0.0;
    for (int i = 0; i <= n; ++i) {
      const double s = i * h, weight = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
      const WindVector w = f.at(c.z0_m + c.v_mps * s + 0.5 * c.a_mps2 * s * s);
      north += weight * w.north_mps * h / 3.0;
      east += weight * w.east_mps * h / 3.0;
    }
    EXPECT_NEAR(d.north_m, north, 1e-5) << c.z0_m;
    EXPECT_NEAR(d.east_m, east, 1e-5) << c.z0_m;
  }
}

// Wind 270/10, course 000, TAS 90 kt: the wind triangle gives heading 354 deg, GS 89.4 kt.
TEST(Wind, TheWindTriangleReferenceCase) {
  const double wca_deg = units::rad_to_deg(std::asin(10.0 / 90.0));  // the wind correction angle
  const double heading_deg = 360.0 - wca_deg;
  EXPECT_NEAR(heading_deg, 354.0, 0.5);
  const double tas_kmh = 90 * kKt * 3.6;
  const FlightPlan plan = with_wind(test::make_plan({{tas_kmh, 0, heading_deg, 0}, {tas_kmh, 0, heading_deg, 10}}),
                                    {{270, 10, std::nullopt}});
  const Trajectory t(plan, AircraftProfile{}, SimOptions{1000, Integrator::Exact});
  const FlightState s = t.state_at(300.0);
  EXPECT_NEAR(units::mps_to_kt(s.ground_speed_mps()), std::sqrt(90.0 * 90.0 - 100.0), 1e-9);
  EXPECT_NEAR(units::mps_to_kt(s.ground_speed_mps()), 89.4, 0.05);
  EXPECT_NEAR(wrap_180(s.track_deg()), 0.0, 1e-9);
  EXPECT_NEAR(s.heading_deg, heading_deg, 1e-12);  // the air's heading is the table's
  EXPECT_NEAR(s.tas_mps, 90 * kKt, 1e-9);          // and so is the airspeed
  EXPECT_NEAR(t.summary().final_position.y, 0.0, 1e-6);
  EXPECT_NEAR(t.summary().final_position.x, std::sqrt(90.0 * 90.0 - 100.0) * kKt * 600.0, 1e-6);
}

// A standard-rate 360 deg turn at 90 kt in a 10 kt wind from 270: a trochoid, the air's circle
// carried east, whose start and end are 10 kt x 120 s apart.
TEST(Wind, ATurnInWindIsATrochoid) {
  const double v_kmh = 90 * kKt * 3.6;
  const FlightPlan plan = with_wind(test::make_plan({{v_kmh, 0, 0, 0}, {v_kmh, 0, 360, 2}}), {{270, 10, std::nullopt}});
  const double v = 90 * kKt, omega = units::deg_to_rad(3.0), r = v / omega;
  for (Integrator scheme : {Integrator::Euler, Integrator::Rk4, Integrator::Exact}) {
    const Trajectory t(plan, AircraftProfile{}, SimOptions{2000, scheme});
    const Vec3 end = t.summary().final_position;
    const double tolerance_m = scheme == Integrator::Euler ? 0.5 : 1e-6;  // Euler's O(dt) error
    EXPECT_NEAR(end.x, 0.0, tolerance_m);
    EXPECT_NEAR(end.y, 10 * kKt * 120.0, tolerance_m);
    if (scheme != Integrator::Exact) continue;
    for (double ts : {17.0, 45.0, 60.0, 101.0}) {  // the trochoid x = r sin wt, y = r (1 - cos wt) + W t
      const Vec3 p = t.state_at(ts).position;
      const double tolerance_between_samples_m = 1e-3;  // positions are linear between the 0.06 s samples
      EXPECT_NEAR(p.x, r * std::sin(omega * ts), tolerance_between_samples_m);
      EXPECT_NEAR(p.y, r * (1 - std::cos(omega * ts)) + 10 * kKt * ts, tolerance_between_samples_m);
    }
  }
}

// A climb through a layer whose wind turns with height: Euler's error falls as 1/n, RK4's as
// 1/n^4 while the climb stays between two layers, and both converge to the exact ground path.
TEST(Wind, TheSchemesConvergeToTheExactGroundPath) {
  const FlightPlan smooth = with_wind(test::make_plan({{200, 10, 0, 0}, {250, 20, 270, 3}, {150, -5, 90, 2}}),
                                      {{270, 20, 0.0}, {10, 40, 6000.0}});
  const auto error = [](const FlightPlan& plan, Integrator scheme, int n) {
    const FinalPosition exact = integrate_final(plan, SimOptions{1, Integrator::Exact});
    return distance_m(integrate_final(plan, SimOptions{n, scheme}).position, exact.position);
  };
  const double euler_order = std::log2(error(smooth, Integrator::Euler, 1000) / error(smooth, Integrator::Euler, 2000));
  EXPECT_NEAR(euler_order, 1.0, 0.02);
  const double rk4_order = std::log2(error(smooth, Integrator::Rk4, 20) / error(smooth, Integrator::Rk4, 40));
  EXPECT_NEAR(rk4_order, 4.0, 0.1);
  // Across layers (kinks in the wind) the schemes still converge.
  const FlightPlan layered = with_wind(smooth, {{270, 20, 300.0}, {10, 40, 600.0}, {90, 10, 900.0}});
  for (Integrator scheme : {Integrator::Euler, Integrator::Rk4}) {
    double last = error(layered, scheme, 10);
    for (int n : {100, 1000, 10000}) {
      const double e = error(layered, scheme, n);
      EXPECT_LT(e, last / 5) << integrator_name(scheme) << " " << n;
      last = e;
    }
  }
}

// The stored trajectory, the stepped and the direct final position walk the same steps.
TEST(Wind, EveryPathToTheFinalPositionAgrees) {
  const FlightPlan plan = with_wind(test::make_plan({{200, 10, 0, 0}, {250, 20, 270, 3}, {150, -5, 90, 2}}),
                                    {{270, 20, 300.0}, {10, 40, 600.0}, {90, 10, 900.0}});
  for (Integrator scheme : {Integrator::Euler, Integrator::Rk4, Integrator::Exact}) {
    const SimOptions options{500, scheme};
    const Vec3 direct = integrate_final_direct(plan, options).position;
    EXPECT_LT(distance_m(integrate_final(plan, options).position, direct), 1e-6) << integrator_name(scheme);
    EXPECT_LT(distance_m(integrate_final_stepped(plan, options).position, direct), 1e-6) << integrator_name(scheme);
    EXPECT_LT(distance_m(Trajectory(plan, AircraftProfile{}, options).summary().final_position, direct), 1e-6);
    EXPECT_LT(distance_m(summarize_flight(plan, AircraftProfile{}, options).final_position, direct), 1e-6);
  }
}

TEST(Wind, ACalmFlightFliesOverTheGroundAsThroughTheAir) {
  const Trajectory t(test::make_plan({{200, 10, 0, 0}, {250, 20, 270, 3}}), AircraftProfile{},
                     SimOptions{100, Integrator::Euler});
  const FlightState s = t.state_at(100.0);
  EXPECT_EQ(s.wind, WindVector{});
  EXPECT_DOUBLE_EQ(s.ground_speed_mps(), s.v_hor_mps);
  EXPECT_NEAR(s.track_deg(), wrap_360(s.heading_deg), 1e-9);
}

}  // namespace
}  // namespace gyropanel
