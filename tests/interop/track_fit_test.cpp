// The fit of a table to a track: synthetic tracks flown from known tables, noise, ground time.
#include "gyropanel/interop/track_fit.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "gyropanel/interop/local_frame.hpp"
#include "gyropanel/model/segment.hpp"
#include "gyropanel/model/table_reader.hpp"
#include "gyropanel/model/table_writer.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel::interop {
namespace {

constexpr std::int64_t kStartMs = 1'700'000'000'000;

Maneuver row(double v_kmh, double vz_kmh, double heading_deg, double duration_min) {
  Maneuver m;
  m.v_hor_mps = units::kmh_to_mps(v_kmh);
  m.v_vert_mps = units::kmh_to_mps(vz_kmh);
  m.heading_deg = heading_deg;
  m.duration_s = duration_min * 60;
  return m;
}

// The plan's exact path sampled every `every_s`, as fixes about (lat0, lon0) at elevation_m.
std::vector<Fix> fixes_of(const FlightPlan& plan, double every_s, double noise_m = 0.0, double elevation_m = 100.0) {
  const LocalFrame frame(47.0, 8.0);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, noise_m > 0 ? noise_m : 1.0);
  std::vector<Fix> fixes;
  double start_s = 0;
  Vec3 at_m;  // where the maneuver in progress starts
  const auto segments = segments_of(plan);
  int line = 1;
  for (const auto& s : segments) {
    for (double tau = std::fmod(every_s - std::fmod(start_s, every_s), every_s); tau < s.duration_s - 1e-9;
         tau += every_s) {
      const Vec3 d = tau > 0 ? integrate_exact(sub_segment(s, 0, tau)).displacement_m : Vec3{};
      const double e = noise_m > 0 ? noise(rng) : 0.0, n = noise_m > 0 ? noise(rng) : 0.0;
      const GeoPoint g = frame.to_geo(at_m.x + d.x + n, at_m.y + d.y + e);
      fixes.push_back(Fix{kStartMs + std::llround((start_s + tau) * 1000), g.lat_deg, g.lon_deg,
                          elevation_m + at_m.z + d.z + (noise_m > 0 ? 0.5 * noise(rng) : 0.0), line++});
    }
    at_m += integrate_exact(s).displacement_m;
    start_s += s.duration_s;
  }
  const GeoPoint g = frame.to_geo(at_m.x, at_m.y);
  fixes.push_back(Fix{kStartMs + std::llround(start_s * 1000), g.lat_deg, g.lon_deg, elevation_m + at_m.z, line});
  return fixes;
}

FlightPlan plan_of(std::vector<Maneuver> rows) {
  FlightPlan p;
  p.maneuvers = std::move(rows);
  return p;
}

// The sum of |heading change| over the table's rows, and whether any row turns against the
// others (rows turning less than a degree are straight).
double table_turn_deg(const FlightPlan& plan) {
  double total = 0;
  for (std::size_t k = 1; k < plan.maneuvers.size(); ++k)
    total += std::abs(plan.maneuvers[k].heading_deg - plan.maneuvers[k - 1].heading_deg);
  return total;
}
bool turns_both_ways(const FlightPlan& plan, double straight_deg = 1.0) {
  bool left = false, right = false;
  for (std::size_t k = 1; k < plan.maneuvers.size(); ++k) {
    const double d = plan.maneuvers[k].heading_deg - plan.maneuvers[k - 1].heading_deg;
    left = left || d < -straight_deg;
    right = right || d > straight_deg;
  }
  return left && right;
}

TEST(TrackFit, AStraightLineIsOneManeuver) {
  const FlightPlan truth = plan_of({row(180, 0, 30, 0), row(180, 0, 30, 5)});
  const TrackFit fit = fit_track(fixes_of(truth, 1.0), FitTolerance{});
  EXPECT_EQ(fit.plan.maneuver_count(), 1);
  EXPECT_LT(fit.deviation.max_horizontal_m, 1.0);
}

TEST(TrackFit, ATableFlownExactlyComesBackWithFewManeuvers) {
  const FlightPlan truth = plan_of({row(0, 0, 0, 0), row(120, 0, 0, 0.5), row(180, 12, 0, 1.0), row(180, 12, 0, 1.75),
                                    row(180, 0, 0, 0.5), row(180, 0, 360, 2.0)});
  const TrackFit fit = fit_track(fixes_of(truth, 1.0), FitTolerance{});
  EXPECT_LE(fit.plan.maneuver_count(), 10);  // 5 in the table flown; the fit's rows fall elsewhere
  EXPECT_EQ(fit.deviation.fixes_outside, 0);
}

TEST(TrackFit, DoesNotTurnNoiseIntoManeuvers) {
  const FlightPlan truth =
      plan_of({row(200, 0, 90, 0), row(200, 0, 90, 10), row(200, 0, 180, 1), row(200, 0, 180, 10)});
  const TrackFit fit = fit_track(fixes_of(truth, 1.0, 4.0), FitTolerance{});
  // 3 flown, 1 260 noisy fixes (the noise reaches 15 m of the 25 m tolerance), turning the one
  // way the aircraft turned but for a 3 degree overshoot where the turn ends.
  EXPECT_LE(fit.plan.maneuver_count(), 12) << format_table_text(fit.plan, {});
  EXPECT_FALSE(turns_both_ways(fit.plan, 4.0)) << format_table_text(fit.plan, {});
  EXPECT_LE(table_turn_deg(fit.plan), 1.25 * 90.0);  // 104 degrees when this was written
  EXPECT_EQ(fit.deviation.fixes_outside, 0);
}

// A synthetic track at the field's level throughout (all altitudes the same) flown at 200 km/h:
// faster than the ground's 35 m/s, so in the air; no row is a wings-level ground row.
TEST(TrackFit, AFastTrackAtFieldLevelIsNotOnTheGround) {
  const FlightPlan truth = plan_of({row(200, 0, 90, 0), row(200, 0, 90, 5), row(200, 0, 180, 1), row(200, 0, 180, 5)});
  const TrackFit fit = fit_track(fixes_of(truth, 1.0), FitTolerance{});
  EXPECT_EQ(fit.deviation.fixes_outside, 0);
  for (const Maneuver& m : fit.plan.maneuvers) EXPECT_FALSE(m.roll_deg.has_value()) << format_table_text(fit.plan, {});
}

TEST(TrackFit, KeepsGroundTimeAsSlowManeuversOnTheMedianField) {
  const FlightPlan truth = plan_of({row(0, 0, 0, 0), row(0, 0, 0, 2), row(20, 0, 90, 1), row(20, 0, 90, 1),
                                    row(200, 0, 90, 0.5), row(200, 20, 90, 2), row(200, 20, 90, 3)});
  const TrackFit fit = fit_track(fixes_of(truth, 1.0, 2.0), FitTolerance{});
  EXPECT_EQ(fit.deviation.fixes_outside, 0);
  ASSERT_GE(fit.plan.maneuvers.size(), 3u);
  EXPECT_LT(units::mps_to_kmh(fit.plan.maneuvers[1].v_hor_mps), 10.0);
  EXPECT_EQ(fit.plan.maneuvers[1].note, "still on the ground");
  EXPECT_NEAR(fit.plan.settings.environment.field_elevation_m, 100.0, 1.0);  // the median while still
}

TEST(TrackFit, TakesTheSettingsFromTheFirstFixAndWritesATableThatReadsBack) {
  const FlightPlan truth = plan_of({row(150, 5, -40, 0), row(150, 0, -400, 3)});
  const std::vector<Fix> fixes = fixes_of(truth, 2.0);
  const TrackFit fit = fit_track(fixes, FitTolerance{});
  EXPECT_EQ(fit.plan.settings.start_time_unix_ms, kStartMs);
  EXPECT_DOUBLE_EQ(fit.plan.settings.environment.origin_lat_deg, fixes[0].lat_deg);
  EXPECT_DOUBLE_EQ(fit.plan.settings.environment.origin_lon_deg, fixes[0].lon_deg);
  EXPECT_EQ(fit.plan.settings.environment.field_elevation_m, 100.0);
  const std::string text = format_table_text(fit.plan, {"a comment"});
  const TableReadResult back = read_table_text(text, "fit.csv");
  ASSERT_TRUE(back.plan) << text;
  EXPECT_TRUE(back.diagnostics.empty()) << format_diagnostic(back.diagnostics.front());
  EXPECT_EQ(back.plan->settings.start_time_unix_ms, kStartMs);
  ASSERT_EQ(back.plan->maneuvers.size(), fit.plan.maneuvers.size());
  for (std::size_t k = 0; k < fit.plan.maneuvers.size(); ++k) {
    EXPECT_EQ(back.plan->maneuvers[k].v_hor_mps, fit.plan.maneuvers[k].v_hor_mps);  // written exactly
    EXPECT_EQ(back.plan->maneuvers[k].heading_deg, fit.plan.maneuvers[k].heading_deg);
    EXPECT_EQ(back.plan->maneuvers[k].note, fit.plan.maneuvers[k].note);
    EXPECT_FALSE(back.plan->maneuvers[k].note.empty());
  }
  const FitDeviation again = measure_deviation(*back.plan, fit.fixes, FitTolerance{});
  EXPECT_NEAR(again.max_horizontal_m, fit.deviation.max_horizontal_m, 1e-6);
  // The left turn through 360 degrees is unwrapped: the heading goes on below -360.
  EXPECT_LT(fit.plan.maneuvers.back().heading_deg, -390.0);
}

// An airliner's ADS-B track: 201 fixes 30 s apart with 10 m of noise (seeded; 95 % of the
// fixes within 10 m, as GPS accuracy is given: 4.1 m north and east, 2 m up); a straight climb, a
// cruise with one right turn of 60 degrees, and a descent with another of 50 (110 in all).
TEST(TrackFit, AnAirlinerTrackComesBackAsAHandfulOfRowsThatTurnOneWay) {
  // Up to 7 000 m and back down to the field.
  const FlightPlan truth = plan_of({row(300, 0, 90, 0), row(800, 30, 90, 25), row(850, 0, 90, 3), row(850, 0, 150, 2),
                                    row(850, 0, 150, 53.5), row(700, -30, 200, 5), row(400, -30, 200, 11.5)});
  const std::vector<Fix> fixes = fixes_of(truth, 30.0, 10.0 / 2.45);
  ASSERT_EQ(fixes.size(), 201u);
  const TrackFit fit = fit_track(fixes, FitTolerance{});
  EXPECT_EQ(fit.deviation.fixes_outside, 0);
  // 6 flown, and 6 when this was written, each within 0.1 km/h and 0.01 degree of the flown
  // row (the search before the final adjustment: 21, the greedy walks: 32; the fit before them:
  // 199, turning 35-50 degrees left and right every 30 s): the 53.5-minute cruise is one row
  // (850.017 km/h, 149.999 degrees), each turn one row.
  ASSERT_EQ(fit.plan.maneuver_count(), 6) << format_table_text(fit.plan, {});
  EXPECT_FALSE(turns_both_ways(fit.plan)) << format_table_text(fit.plan, {});
  EXPECT_LE(table_turn_deg(fit.plan), 1.25 * 110.0 + 180.0);
  for (std::size_t k = 0; k < truth.maneuvers.size(); ++k) {
    const Maneuver &flown = truth.maneuvers[k], &fitted = fit.plan.maneuvers[k];
    EXPECT_NEAR(units::mps_to_kmh(fitted.v_hor_mps), units::mps_to_kmh(flown.v_hor_mps), 0.2) << k;
    EXPECT_NEAR(units::mps_to_kmh(fitted.v_vert_mps), units::mps_to_kmh(flown.v_vert_mps), 0.1) << k;
    EXPECT_NEAR(fitted.heading_deg, flown.heading_deg, 0.01) << k;
    EXPECT_NEAR(fitted.duration_s, flown.duration_s, 1e-6) << k;
  }
}

// A steady 3 deg/s turn sampled every 4 s (five circles, 2 minutes each): at most one or two
// rows a circle, as the issue asks; the turn flown is one row, and so is the fit, with exact
// fixes and with 3 m of noise, when this was written (before the final adjustment: 10 and 5),
// never turning back.
TEST(TrackFit, ASteadyTurnIsOneOrTwoRowsACircle) {
  for (const double noise_m : {0.0, 3.0}) {
    const FlightPlan truth = plan_of({row(200, 0, 0, 0), row(200, 0, 1800, 10)});
    const TrackFit fit = fit_track(fixes_of(truth, 4.0, noise_m), FitTolerance{});
    EXPECT_EQ(fit.deviation.fixes_outside, 0) << noise_m;
    EXPECT_LE(fit.plan.maneuver_count(), 1) << noise_m << "\n" << format_table_text(fit.plan, {});
    EXPECT_FALSE(turns_both_ways(fit.plan)) << noise_m;
    EXPECT_LE(table_turn_deg(fit.plan), 1800.0 + 10.0) << noise_m;
  }
}

TrackFit fit_file(const std::string& name, TrackFormat format) {
  std::string path = GYROPANEL_SOURCE_DIR;
  path.append("/tests/data/tracks/").append(name);
  const TrackReadResult r = read_track_file(path, format);
  EXPECT_FALSE(has_errors(r.diagnostics));
  return fit_track(clean_track(r.fixes).fixes, FitTolerance{});
}

// A mistyped date puts centuries between two fixes: the path between them is checked at a
// bounded number of moments, so the fit ends (the fuzzer found it checking every second of them).
TEST(TrackFit, ACenturiesWideGapBetweenFixesIsFittedInBoundedTime) {
  const TrackReadResult r = read_track_text(
      "time,lat,lon,alt\n1009-02-17T00:00:00Z,47.5,8.25,400\n"
      "1550361601,47.5,8.2501,401\n1550361602,47.5001,8.250,342\n",
      TrackFormat::Csv, "gap.csv");
  ASSERT_FALSE(has_errors(r.diagnostics));
  const TrackFit fit = fit_track(clean_track(r.fixes).fixes, FitTolerance{});
  EXPECT_GE(fit.plan.maneuvers.size(), 2u);
  EXPECT_TRUE(std::isfinite(fit.deviation.max_horizontal_m));
}

// The glider: aero-tow, then about 60 thermalling circles over two hours.
TEST(TrackFitReal, TheThermallingGliderIsManyTurnsWithinTolerance) {
  const TrackFit fit = fit_file("igc_glider_Discus2c_C-GCFP_Florida_2019-02-17.igc", TrackFormat::Igc);
  EXPECT_EQ(fit.deviation.fixes_outside, 0);
  EXPECT_LE(fit.deviation.max_horizontal_m, 25.0 + 1e-6);
  EXPECT_LE(fit.deviation.max_vertical_m, 12.0 + 1e-6);
  // 466 when this was written (the search before the final adjustment: 582, the greedy walks:
  // 627), against 544 with the fit before them (which turned faster than the aircraft may).
  EXPECT_LE(fit.plan.maneuver_count(), 466);
  double turned_deg = 0;
  for (std::size_t k = 1; k < fit.plan.maneuvers.size(); ++k)
    turned_deg += std::abs(fit.plan.maneuvers[k].heading_deg - fit.plan.maneuvers[k - 1].heading_deg);
  EXPECT_GT(turned_deg / 360.0, 50.0);
}

// The Cessna: taxi, take-off roll and the first climb.
TEST(TrackFitReal, TheCessnaTaxisSlowlyThenClimbs) {
  const TrackFit fit = fit_file("gpx_Cessna_T182T_G1000_KPVU_takeoff_2014-03-29.gpx", TrackFormat::Gpx);
  // The turns onto the taxiway and the runway are nosewheel turns, wings level: within tolerance.
  EXPECT_EQ(fit.deviation.fixes_outside, 0);
  EXPECT_LE(fit.deviation.max_horizontal_m, 25.0 + 1e-6);
  EXPECT_LE(fit.deviation.max_vertical_m, 12.0 + 1e-6);
  EXPECT_LE(fit.plan.maneuver_count(), 16);                             // 16 when this was written, for 442 fixes
  EXPECT_LT(units::mps_to_kmh(fit.plan.maneuvers[1].v_hor_mps), 40.0);  // taxiing
  EXPECT_GT(units::mps_to_kmh(fit.plan.maneuvers.back().v_hor_mps), 120.0);
  EXPECT_NEAR(fit.plan.settings.environment.field_elevation_m, 1377.0, 1.0);
}

}  // namespace
}  // namespace gyropanel::interop
