// The parts of the track fit on their own: the rows' rounding, the notes, the smoothing of the
// track, the final adjustment and the deviation measure.
#include <cmath>

#include <gtest/gtest.h>

#include "gyropanel/interop/fit_adjust.hpp"
#include "gyropanel/interop/fit_merge.hpp"
#include "gyropanel/interop/fit_notes.hpp"
#include "gyropanel/interop/fit_rows.hpp"
#include "gyropanel/interop/track_fit.hpp"
#include "gyropanel/interop/track_smoothing.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel::interop::fit {
namespace {

Knot knot(double t_s, Vec3 position_m, double v_kmh, double heading_deg) {
  Knot k;
  k.t_s = t_s;
  k.position_m = position_m;
  k.values.v_hor_mps = units::kmh_to_mps(v_kmh);
  k.values.heading_deg = heading_deg;
  return k;
}

TEST(FitRows, RoundsSpeedsAndHeadingAsTheTableWritesThem) {
  const RowValues r = rounded(units::kmh_to_mps(123.45678), units::kmh_to_mps(-7.0004), units::deg_to_rad(90.00049));
  EXPECT_EQ(r.v_hor_mps, units::kmh_to_mps(123.457));
  EXPECT_EQ(r.v_vert_mps, units::kmh_to_mps(-7.0));
  EXPECT_EQ(r.heading_deg, 90.0);
}

TEST(FitRows, StandingStillHasNoClimbRate) {
  const RowValues r = rounded(0.2, 0.4, 0.0);
  EXPECT_EQ(r.v_hor_mps, 0.0);
  EXPECT_EQ(r.v_vert_mps, 0.0);
}

TEST(FitNotes, NamesAClimbingLeftTurnThatSpeedsUp) {
  const Knot a = knot(0, {0, 0, 100}, 150, 90);
  const Knot b = knot(60, {0, 0, 200}, 180, -180);
  EXPECT_EQ(maneuver_note(a, b), "climb, left turn 270°, speeding up");
}

TEST(FitNotes, SaysStillOnTheGroundAndTaxiNearTheField) {
  EXPECT_EQ(maneuver_note(knot(0, {}, 0, 0), knot(30, {}, 0, 0)), "still on the ground");
  EXPECT_EQ(maneuver_note(knot(0, {}, 20, 0), knot(30, {100, 0, 0}, 25, 5)), "taxi");
  EXPECT_EQ(maneuver_note(knot(0, {0, 0, 500}, 200, 0), knot(30, {1000, 0, 500}, 200, 5)), "level, straight");
}

TEST(FitNotes, PlanStartsWithTheStartOfTheTrackAndTimesTheRows) {
  const FlightPlan plan = plan_of({knot(0, {}, 0, 0), knot(90, {0, 0, 300}, 180, 0)});
  ASSERT_EQ(plan.maneuvers.size(), 2u);
  EXPECT_EQ(plan.maneuvers[0].note, "start of the track");
  EXPECT_EQ(plan.maneuvers[1].duration_s, 90.0);
  EXPECT_EQ(plan.maneuvers[1].note, "climb, straight, speeding up");  // 300 m up: not low
}

TEST(TrackSmoothing, AStraightLineHasItsSpeedClimbAndCourseAtEveryFix) {
  std::vector<LocalFix> fixes;
  for (int k = 0; k < 30; ++k) fixes.push_back(LocalFix{double(k), Vec3{-30.0 * k, 40.0 * k, 2.0 * k}, k + 1});
  const SmoothedVelocity v = smooth_velocity(fixes);
  for (std::size_t i = 0; i < fixes.size(); ++i) {
    EXPECT_NEAR(v.v_hor_mps[i], 50.0, 1e-9);
    EXPECT_NEAR(v.v_vert_mps[i], 2.0, 1e-9);
    EXPECT_NEAR(v.course_rad[i], std::atan2(40.0, -30.0), 1e-12);
  }
}

// The field elevation is taken from the motion of the track's first 2 minutes and a few seconds,
// not of all of it: the horizontal motion there is the same to the bit either way (nor do the
// heights change it), at a fix a second or ten a second, standing, taxiing and turning.
TEST(TrackSmoothing, TheStartsHorizontalMotionIsTheWholeTracksToTheBit) {
  for (const double step_s : {1.0, 0.1}) {
    std::vector<LocalFix> fixes;
    for (int k = 0; k * step_s <= 900.0; ++k) {
      const double t = k * step_s, v = t < 100.0 ? 0.0 : std::min(30.0, 0.5 * (t - 100.0));
      const double h = t < 140.0 ? 0.0 : 0.05 * (t - 140.0);  // turning from 140 s on
      const double jitter = 0.7 * std::sin(12.9898 * k);
      fixes.push_back(LocalFix{t, Vec3{v * t * std::cos(h) + jitter, v * t * std::sin(h) - jitter, 3.0 * jitter}, k});
    }
    std::size_t end = 0;
    while (fixes[end].t_s <= 125.0) ++end;
    const SmoothedVelocity whole = smooth_velocity(fixes);
    const SmoothedVelocity start =
        smooth_velocity(std::vector<LocalFix>(fixes.begin(), fixes.begin() + std::ptrdiff_t(end + 8)));
    for (std::size_t i = 0; fixes[i].t_s <= 120.0; ++i) EXPECT_EQ(start.v_hor_mps[i], whole.v_hor_mps[i]) << i;
  }
}

// A cruise of 40 minutes at 850 km/h on 150 degrees (fixes every 30 s, 7 000 m up), cut into
// rows of 5 minutes whose values ring about the flown ones (0.1 km/h, 0.002 degrees: within the
// tolerance), comes back as one row with the flown speed and heading: the adjustment takes out
// every row between the first and the last.
TEST(FitAdjust, ACruiseCutIntoRowsThatRingComesBackAsOneRowWithItsSpeedAndHeading) {
  const double v_mps = units::kmh_to_mps(850.0), heading_rad = units::deg_to_rad(150.0);
  std::vector<LocalFix> fixes;
  for (int k = 0; k <= 80; ++k) {
    const double t_s = 30.0 * k;
    fixes.push_back(
        LocalFix{t_s, Vec3{v_mps * t_s * std::cos(heading_rad), v_mps * t_s * std::sin(heading_rad), 7000.0}, k + 1});
  }
  SmoothedVelocity motion = smooth_velocity(fixes);
  hold_ground_courses(fixes, motion);
  const FitInput in(fixes, motion, FitTolerance{});
  std::vector<Knot> knots;
  for (int k = 0; k <= 8; ++k) {
    const double ring = k % 2 == 0 ? 1.0 : -1.0;
    Knot row = knot(300.0 * k, fixes[0].position_m, 850.0 + 0.1 * ring, 150.0 + 0.002 * ring);
    row.fix = 10 * k;
    knots.push_back(row);
  }
  ASSERT_TRUE(fly_from(in, knots, 0));  // within the tolerance as they are
  adjust_rows(in, knots);
  ASSERT_EQ(knots.size(), 2u);
  EXPECT_NEAR(units::mps_to_kmh(knots[0].values.v_hor_mps), 850.0, 0.002);
  EXPECT_NEAR(units::mps_to_kmh(knots[1].values.v_hor_mps), 850.0, 0.002);
  EXPECT_NEAR(knots[0].values.heading_deg, 150.0, 0.001);
  EXPECT_NEAR(knots[1].values.heading_deg, 150.0, 0.001);
  EXPECT_NEAR(knots[1].values.v_vert_mps, 0.0, 1e-3);
  EXPECT_TRUE(fly_from(in, knots, 0));
}

// A take-off: a ground roll at 30 m/s for a minute, then a straight climb at 3 m/s (a fix a
// second), in rows every 30 s. The rows from the ground into the air keep the values the search
// gave them (in a wind, when the table leaves the ground decides where the air carries it); the
// straight climb after them comes out.
TEST(FitAdjust, LeavesTheRowsAboutATakeOffAsTheyAre) {
  std::vector<LocalFix> fixes;
  for (int t = 0; t <= 600; ++t)
    fixes.push_back(LocalFix{double(t), Vec3{30.0 * t, 0.0, t > 60 ? 3.0 * (t - 60) : 0.0}, t + 1});
  SmoothedVelocity motion = smooth_velocity(fixes);
  hold_ground_courses(fixes, motion);
  const FitInput in(fixes, motion, FitTolerance{});
  std::vector<Knot> knots;
  for (const int t :
       {0, 30, 60, 61, 90, 120, 150, 180, 210, 240, 270, 300, 330, 360, 390, 420, 450, 480, 510, 540, 570, 600}) {
    Knot row = knot(t, fixes[0].position_m, units::mps_to_kmh(30.0), 0.0);
    row.fix = t;
    row.values.v_vert_mps = t > 60 ? 3.0 : 0.0;
    row.wings_level = in.on_ground(t);
    knots.push_back(row);
  }
  ASSERT_TRUE(fly_from(in, knots, 0));
  const std::vector<Knot> before = knots;
  adjust_rows(in, knots);
  EXPECT_LT(knots.size(), before.size() - 10);
  ASSERT_GE(knots.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {  // to the first row in the air (at 90 s)
    EXPECT_EQ(knots[k].fix, before[k].fix) << k;
    EXPECT_EQ(knots[k].values.v_hor_mps, before[k].values.v_hor_mps) << k;
    EXPECT_EQ(knots[k].values.v_vert_mps, before[k].values.v_vert_mps) << k;
    EXPECT_EQ(knots[k].values.heading_deg, before[k].values.heading_deg) << k;
  }
  EXPECT_TRUE(fly_from(in, knots, 0));
}

TEST(FitDeviation, MeasuresTheFixFarthestFromThePlan) {
  FlightPlan plan;
  plan.maneuvers.resize(2);
  plan.maneuvers[0].v_hor_mps = 10.0;
  plan.maneuvers[1].v_hor_mps = 10.0;
  plan.maneuvers[1].duration_s = 100.0;
  const std::vector<LocalFix> fixes = {{0, {0, 0, 0}, 1}, {50, {500, 3, 0}, 2}, {100, {1000, 0, -4}, 3}};
  const FitDeviation d = measure_deviation(plan, fixes, FitTolerance{2.0, 12.0});
  EXPECT_NEAR(d.max_horizontal_m, 3.0, 1e-9);
  EXPECT_EQ(d.worst_horizontal_line, 2);
  EXPECT_NEAR(d.max_vertical_m, 4.0, 1e-9);
  EXPECT_EQ(d.worst_vertical_line, 3);
  EXPECT_EQ(d.fixes_outside, 1);
}

}  // namespace
}  // namespace gyropanel::interop::fit
