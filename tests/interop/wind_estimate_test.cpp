// The wind from a track's circling (the drift of the circles' centres), `import --wind`'s
// values, the airborne time of a table, and a thermalling glider imported in its wind: a
// synthetic track of circles in a known wind, and the bundled glider's IGC.
#include "gyropanel/interop/wind_estimate.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "gyropanel/interop/local_frame.hpp"
#include "gyropanel/interop/track_import.hpp"
#include "gyropanel/interop/track_wind.hpp"
#include "gyropanel/model/trajectory.hpp"
#include "support/plan_builders.hpp"
#include "support/test_constants.hpp"

namespace gyropanel::interop {
namespace {

using test::kKt;
using test::kPi;

// Circles at `rate_dps` and `tas_kt` through the air, carried by the wind from `from_deg` at
// `wind_kt`, a fix every `step_s`, with a deterministic jitter of `noise_m` on each fix.
std::vector<LocalFix> circles_in_wind(double rate_dps, double tas_kt, double from_deg, double wind_kt, double span_s,
                                      double step_s, double noise_m, double start_heading_deg = 30.0) {
  const double omega = rate_dps * kPi / 180.0, v = tas_kt * kKt, r = v / omega;
  const double wn = -wind_kt * kKt * std::cos(from_deg * kPi / 180.0);
  const double we = -wind_kt * kKt * std::sin(from_deg * kPi / 180.0);
  std::vector<LocalFix> out;
  for (int i = 0; i * step_s <= span_s; ++i) {
    const double t = i * step_s, h = start_heading_deg * kPi / 180.0 + omega * t;
    const double jitter_n = noise_m * std::sin(12.9898 * i), jitter_e = noise_m * std::cos(78.233 * i);
    // The air path: heading h, so the position about the centre is r (-sin h0 ... ), integrated.
    const double n = r * (std::sin(h) - std::sin(h - omega * t)) + wn * t + jitter_n;
    const double e = r * (-std::cos(h) + std::cos(h - omega * t)) + we * t + jitter_e;
    out.push_back(LocalFix{t, Vec3{n, e, 1000.0}, i + 1});
  }
  return out;
}

TEST(WindEstimate, TheDriftOfCirclesIsTheWind) {
  // 3 deg/s at 45 kt TAS in a wind from 270 at 15 kt: 5 full circles of 120 s.
  const CirclingWind w = estimate_wind_from_circling(circles_in_wind(3.0, 45.0, 270.0, 15.0, 610.0, 2.0, 0.0));
  ASSERT_TRUE(w.wind);
  EXPECT_EQ(w.circles, 5);
  EXPECT_NEAR(wind_from_deg(*w.wind), 270.0, 2.0);
  EXPECT_NEAR(wind_speed_kt(*w.wind), 15.0, 1.0);
  // A glider's thermal: 20 deg/s left at 50 kt in 240/12, a fix every 3 s.
  const CirclingWind left = estimate_wind_from_circling(circles_in_wind(-20.0, 50.0, 240.0, 12.0, 200.0, 3.0, 2.0));
  ASSERT_TRUE(left.wind);
  EXPECT_GE(left.circles, 10);
  EXPECT_NEAR(wind_from_deg(*left.wind), 240.0, 3.0);
  EXPECT_NEAR(wind_speed_kt(*left.wind), 12.0, 1.0);
}

// GPS jitter of 3 m on every fix, at turn rates from a slow 3 deg/s to a glider's 20 deg/s and a
// fix every 1, 2 or 4 s: five circles at 45 kt TAS in a wind from 270 at 15 kt give the wind
// from four circles or more. (A course between two fixes a second apart, 23 m, moves by up to
// 20 degrees with such jitter, more than a slow circle turns between them; the course of a
// chord 8 s long moves by a degree or two.)
TEST(WindEstimate, CirclesWithGpsJitterGiveTheWindAtEveryTurnRate) {
  for (double rate_dps : {3.0, 6.0, 10.0, 20.0})
    for (double step_s : {1.0, 2.0, 4.0}) {
      const double span_s = 5 * 360.0 / rate_dps + 5.0;
      const CirclingWind w =
          estimate_wind_from_circling(circles_in_wind(rate_dps, 45.0, 270.0, 15.0, span_s, step_s, 3.0));
      ASSERT_TRUE(w.wind) << rate_dps << " deg/s, a fix every " << step_s << " s";
      EXPECT_GE(w.circles, 4) << rate_dps << " " << step_s;
      EXPECT_NEAR(wind_from_deg(*w.wind), 270.0, 2.0) << rate_dps << " " << step_s;
      EXPECT_NEAR(wind_speed_kt(*w.wind), 15.0, 0.5) << rate_dps << " " << step_s;
      // Left-hand circles too.
      const CirclingWind left =
          estimate_wind_from_circling(circles_in_wind(-rate_dps, 45.0, 270.0, 15.0, span_s, step_s, 3.0));
      ASSERT_TRUE(left.wind) << -rate_dps << " " << step_s;
      EXPECT_NEAR(wind_from_deg(*left.wind), 270.0, 2.0) << -rate_dps << " " << step_s;
      EXPECT_NEAR(wind_speed_kt(*left.wind), 15.0, 0.5) << -rate_dps << " " << step_s;
    }
}

TEST(WindEstimate, FewerThanTwoCirclesOrAStraightLineGiveNone) {
  EXPECT_FALSE(estimate_wind_from_circling(circles_in_wind(3.0, 45.0, 270.0, 15.0, 200.0, 2.0, 0.0)).wind);
  std::vector<LocalFix> straight;
  for (int i = 0; i < 600; ++i) straight.push_back(LocalFix{double(i), Vec3{50.0 * i, 3.0 * std::sin(i), 0}, i + 1});
  EXPECT_FALSE(estimate_wind_from_circling(straight).wind);
}

// A flight with no circle, recorded every 27.7 ms with 3 m of GPS noise on each fix (as the
// benchmark's flight 1): straight legs at 60 m/s and turns of 90, 180 and 270 degrees at 3 deg/s
// between them, each way. Between fixes 1.7 m apart the noise turns the course by tens of
// degrees from fix to fix; no wind is found in it (it once gave 216 degrees at 13.8 kt).
TEST(WindEstimate, ANoisyFlightAtAHighRateWithoutCirclesGivesNone) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise_m(0.0, 3.0);
  const double step_s = 0.0277, v_mps = 60.0;
  std::vector<LocalFix> fixes;
  double t_s = 0.0, n_m = 0.0, e_m = 0.0, heading_rad = 0.0;
  const auto fly = [&](double seconds, double rate_dps) {
    for (double s = 0.0; s < seconds; s += step_s, t_s += step_s) {
      heading_rad += rate_dps * kPi / 180.0 * step_s;
      n_m += v_mps * std::cos(heading_rad) * step_s;
      e_m += v_mps * std::sin(heading_rad) * step_s;
      fixes.push_back(LocalFix{t_s, Vec3{n_m + noise_m(rng), e_m + noise_m(rng), 500.0 + noise_m(rng)}, 0});
    }
  };
  for (const double turn_deg : {90.0, -180.0, 270.0, -270.0, 180.0}) {
    fly(120.0, 0.0);
    fly(std::abs(turn_deg) / 3.0, std::copysign(3.0, turn_deg));
  }
  fly(120.0, 0.0);
  const CirclingWind w = estimate_wind_from_circling(fixes);
  EXPECT_FALSE(w.wind) << fixes.size() << " fixes: " << w.circles << " circles, wind from "
                       << (w.wind ? wind_from_deg(*w.wind) : 0.0) << " at " << (w.wind ? wind_speed_kt(*w.wind) : 0.0);
}

TEST(WindEstimate, TheImportsWindValues) {
  EXPECT_EQ(parse_import_wind("auto")->kind, ImportWindChoice::Kind::Auto);
  EXPECT_EQ(parse_import_wind("none")->kind, ImportWindChoice::Kind::None);
  const std::optional<ImportWindChoice> given = parse_import_wind("250@12.5");
  ASSERT_TRUE(given);
  EXPECT_EQ(given->kind, ImportWindChoice::Kind::Given);
  EXPECT_EQ(given->given, (WindLayer{250, 12.5, std::nullopt}));
  std::string why;
  for (const char* bad : {"", "Auto", "250", "250@x", "400@10", "250@300", "250@10@3000", "-1@5"}) {
    EXPECT_FALSE(parse_import_wind(bad, &why)) << bad;
    EXPECT_EQ(why.rfind("expected auto, none or FROM_DEG@KT: ", 0), 0u) << why;
  }
}

// Standing 60 s, rolling to 150 km/h over 30 s (airborne from 35 kt, 12.96 s in), then flying.
TEST(WindEstimate, ATablesAirborneTimeIsTheModels) {
  const FlightPlan plan = test::make_plan({{0, 0, 90, 0}, {0, 0, 90, 1}, {150, 0, 90, 0.5}, {150, 10, 90, 2}});
  const double lift_off_s = 60.0 + 30.0 * (35 * kKt) / (150 / 3.6);
  const std::vector<double> tau = air_times_s(plan, {0.0, 60.0, 70.0, 90.0, 200.0, 210.0, 300.0});
  const std::vector<double> expected{
      0.0, 0.0, 0.0, 90.0 - lift_off_s, 200.0 - lift_off_s, 210.0 - lift_off_s, 210.0 - lift_off_s};
  ASSERT_EQ(tau.size(), expected.size());
  for (std::size_t i = 0; i < tau.size(); ++i) EXPECT_NEAR(tau[i], expected[i], 1e-9) << i;
}

std::string glider_track() {
  std::string track = GYROPANEL_SOURCE_DIR;
  track.append("/tests/data/tracks/igc_glider_Discus2c_C-GCFP_Florida_2019-02-17.igc");
  return track;
}

// The median over the flight of the true airspeed's swing (max - min) within each 30 s (a
// circle of the glider's takes about 25 s), sampled every second.
double median_airspeed_swing_kt(const FlightPlan& plan) {
  const Trajectory t(plan, AircraftProfile{}, SimOptions{20, Integrator::Exact});
  std::vector<double> swings;
  for (double a = 0.0; a + 30.0 <= t.duration_s(); a += 30.0) {
    double lo = 1e9, hi = -1e9;
    for (double s = a; s <= a + 30.0; s += 1.0) {
      lo = std::min(lo, t.state_at(s).tas_mps);
      hi = std::max(hi, t.state_at(s).tas_mps);
    }
    swings.push_back(units::mps_to_kt(hi - lo));
  }
  std::nth_element(swings.begin(), swings.begin() + swings.size() / 2, swings.end());
  return swings[swings.size() / 2];
}

// The farthest the table's path, flown in its wind by the model (the exact scheme), passes from
// the track's own fixes, horizontally (m).
double max_ground_deviation_m(const FlightPlan& plan) {
  const CleanTrack clean = clean_track(read_track_file(glider_track(), TrackFormat::Igc).fixes);
  const LocalFrame frame(clean.fixes.front().lat_deg, clean.fixes.front().lon_deg);
  const Trajectory t(plan, AircraftProfile{}, SimOptions{200, Integrator::Exact});
  double worst = 0.0;
  for (const Fix& f : clean.fixes) {
    const LocalPoint p = frame.to_local(f.lat_deg, f.lon_deg);
    const Vec3 at = t.state_at(double(f.time_unix_ms - clean.fixes.front().time_unix_ms) / 1000.0).position;
    worst = std::max(worst, std::hypot(at.x - p.x_north_m, at.y - p.y_east_m));
  }
  return worst;
}

// The wind the glider's circles give (the auto estimate's, given here).
const ImportWindChoice kGlidersWind{ImportWindChoice::Kind::Given, WindLayer{202, 12.2, std::nullopt}};

TrackImport glider_import(const ImportWindChoice& wind) {
  return import_track(glider_track(), TrackFormat::Igc, {}, "g.igc", "g.csv", "a test", {}, std::nullopt, wind);
}

TEST(WindEstimate, TheGlidersAirspeedIsSteadierInItsWind) {
  const TrackImport calm = glider_import(ImportWindChoice{ImportWindChoice::Kind::None, {}});
  const TrackImport windy = glider_import(kGlidersWind);
  ASSERT_TRUE(calm.ok());
  ASSERT_TRUE(windy.ok());
  EXPECT_EQ(calm.table_text.find("#! wind"), std::string::npos);
  ASSERT_TRUE(windy.wind.wind);
  EXPECT_NE(windy.table_text.find("#! wind = 202@12.2"), std::string::npos);
  const double calm_swing_kt = median_airspeed_swing_kt(calm.plan),
               windy_swing_kt = median_airspeed_swing_kt(windy.plan);
  std::printf(
      "glider: %s; airspeed swing in 30 s, median: %.1f kt without the wind, %.1f kt with it; "
      "%d and %d fixes beyond the tolerance, max %.1f and %.1f m\n",
      windy.wind.how.c_str(), calm_swing_kt, windy_swing_kt, calm.deviation.fixes_outside,
      windy.deviation.fixes_outside, calm.deviation.max_horizontal_m, windy.deviation.max_horizontal_m);
  EXPECT_LT(windy_swing_kt, 0.7 * calm_swing_kt);  // 20.3 kt and 12.1 kt measured
  // The import's deviation is the model's own: the table flown in its wind by the exact scheme.
  const double ground_m = max_ground_deviation_m(windy.plan);
  std::printf("glider: the path flown in the wind passes at most %.1f m from a fix\n", ground_m);
  EXPECT_NEAR(ground_m, windy.deviation.max_horizontal_m, 0.5);
}

// `--wind auto` finds the glider's wind in its circles and keeps it, and flown in that wind the
// glider's table is within the tolerance of every fix: it lands 6 m above its take-off and
// stands there on its wheels (the model's ground, wind.hpp, is the fit's 15 m). It needs fewer
// rows than the 544 of the fit before this session's.
TEST(WindEstimate, TheGlidersTableInItsWindIsWithinTheTolerance) {
  const TrackImport windy = glider_import(ImportWindChoice{});
  ASSERT_TRUE(windy.ok());
  ASSERT_TRUE(windy.wind.wind);
  EXPECT_EQ(*windy.wind.wind, kGlidersWind.given);
  EXPECT_EQ(windy.wind.how, "wind 202° at 12.2 kt, from 73 circles");
  EXPECT_NE(windy.table_text.find("#! wind = 202@12.2"), std::string::npos);
  EXPECT_EQ(windy.deviation.fixes_outside, 0);
  EXPECT_LT(windy.plan.maneuver_count(), 544);
  std::printf("glider in its wind: %d rows, %d fixes beyond the tolerance\n", windy.plan.maneuver_count(),
              windy.deviation.fixes_outside);
}

// A track no table can fly in the wind its circles show: a run along the ground at 40 kt
// downwind (a wind from 270 at 15 kt) for 2 min, a climb to 30 m, then three 3 deg/s circles at
// 45 kt through the air. In the wind the run is 25 kt through the air, so the model has it on its
// wheels at 25 kt over the ground (below the flying speed), or at 40 kt through the air and
// 55 kt over the ground: neither is the run. Fixes every 2 s.
std::vector<Fix> downwind_run_then_circles() {
  std::vector<LocalFix> local;
  const double run_mps = 40 * kKt;
  for (int i = 0; 2.0 * i < 120.0; ++i) local.push_back(LocalFix{2.0 * i, Vec3{0.0, run_mps * 2.0 * i, 0.0}, 0});
  for (int i = 0; 2.0 * i < 30.0; ++i) {  // 40 to 60 kt east over the ground, 1 m/s up
    const double s = 2.0 * i, v0 = run_mps, a = (60 * kKt - run_mps) / 30.0;
    local.push_back(LocalFix{120.0 + s, Vec3{0.0, run_mps * 120.0 + v0 * s + 0.5 * a * s * s, s}, 0});
  }
  const Vec3 at = Vec3{0.0, run_mps * 120.0 + (run_mps + 60 * kKt) / 2.0 * 30.0, 30.0};
  for (LocalFix f : circles_in_wind(3.0, 45.0, 270.0, 15.0, 360.0, 2.0, 0.0, 90.0)) {
    f.t_s += 150.0;
    f.position_m = Vec3{at.x + f.position_m.x, at.y + f.position_m.y, 30.0};
    local.push_back(f);
  }
  const LocalFrame frame(28.4, -81.8);
  std::vector<Fix> fixes;
  for (const LocalFix& f : local) {
    const GeoPoint g = frame.to_geo(f.position_m.x, f.position_m.y);
    fixes.push_back(Fix{1550000000000 + std::int64_t(std::llround(f.t_s * 1000.0)), g.lat_deg, g.lon_deg,
                        100.0 + f.position_m.z, int(fixes.size()) + 1});
  }
  return fixes;
}

// `--wind auto` does not use a wind that flies the table farther from the fixes than calm air
// does: the track is fitted without it, and the report says what was found and why it was not
// used. A wind given on the command line is kept whatever it misses.
TEST(WindEstimate, AnAutoWindThatMissesMoreFixesThanCalmAirIsNotUsed) {
  const std::vector<Fix> fixes = downwind_run_then_circles();
  ImportedWind calm_wind, auto_wind, given_wind;
  const TrackFit calm = fit_track_in_wind(fixes, {}, ImportWindChoice{ImportWindChoice::Kind::None, {}}, calm_wind);
  const TrackFit automatic = fit_track_in_wind(fixes, {}, ImportWindChoice{}, auto_wind);
  const TrackFit given = fit_track_in_wind(
      fixes, {}, ImportWindChoice{ImportWindChoice::Kind::Given, WindLayer{270, 15, std::nullopt}}, given_wind);
  std::printf("downwind run: %s; %d fixes beyond in calm air, %d in the given wind\n", auto_wind.how.c_str(),
              calm.deviation.fixes_outside, given.deviation.fixes_outside);
  EXPECT_GT(given.deviation.fixes_outside, calm.deviation.fixes_outside);
  ASSERT_TRUE(given_wind.wind);
  EXPECT_FALSE(auto_wind.wind);
  EXPECT_TRUE(automatic.plan.settings.environment.wind.empty());
  EXPECT_EQ(auto_wind.how.rfind("no wind: the circles give wind 2", 0), 0u) << auto_wind.how;
  EXPECT_NE(auto_wind.how.find("imports it anyway"), std::string::npos) << auto_wind.how;
  EXPECT_EQ(automatic.deviation.fixes_outside, calm.deviation.fixes_outside);
  EXPECT_EQ(automatic.plan.maneuver_count(), calm.plan.maneuver_count());
}

}  // namespace
}  // namespace gyropanel::interop
