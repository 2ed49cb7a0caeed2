// The closed-form integrals against independent oracles: textbook results for straight lines
// and circles, and a brute-force midpoint sum written here from scratch.
#include "gyropanel/model/segment.hpp"

#include <cmath>
#include <iterator>
#include <vector>

#include <gtest/gtest.h>

#include "gyropanel/model/units.hpp"

namespace gyropanel {
namespace {

using units::deg_to_rad;

// Midpoint rule with many sub-steps: slow, simple, independent of segment.cpp.
SegmentIntegral brute_force(const Segment& s, int n = 2'000'000) {
  SegmentIntegral r{};
  const double dt = s.duration_s / n;
  for (int i = 0; i < n; ++i) {
    const double f = (i + 0.5) / n;
    const double v = s.v_hor0_mps + (s.v_hor1_mps - s.v_hor0_mps) * f;
    const double w = s.v_vert0_mps + (s.v_vert1_mps - s.v_vert0_mps) * f;
    const double h = s.heading0_rad + (s.heading1_rad - s.heading0_rad) * f;
    r.displacement_m.x += v * std::cos(h) * dt;
    r.displacement_m.y += v * std::sin(h) * dt;
    r.displacement_m.z += w * dt;
    r.path_m += std::sqrt(v * v + w * w) * dt;
    r.tas_squared_integral += (v * v + w * w) * dt;
  }
  return r;
}

TEST(SegmentExact, StraightLineAtConstantSpeed) {
  const Segment s{50, 50, 3, 3, deg_to_rad(30), deg_to_rad(30), 100};
  const SegmentIntegral r = integrate_exact(s);
  EXPECT_NEAR(r.displacement_m.x, 5000 * std::cos(deg_to_rad(30)), 1e-9);
  EXPECT_NEAR(r.displacement_m.y, 5000 * std::sin(deg_to_rad(30)), 1e-9);
  EXPECT_NEAR(r.displacement_m.z, 300, 1e-12);
  EXPECT_NEAR(r.path_m, 100 * std::sqrt(50.0 * 50 + 9), 1e-9);
}

TEST(SegmentExact, AcceleratingStraightLineCoversTheMeanSpeed) {
  const Segment s{0, 60, 0, 0, 0, 0, 120};
  const SegmentIntegral r = integrate_exact(s);
  EXPECT_NEAR(r.displacement_m.x, 30.0 * 120, 1e-9);
  EXPECT_NEAR(r.displacement_m.y, 0.0, 1e-12);
  EXPECT_NEAR(r.path_m, 30.0 * 120, 1e-9);
}

TEST(SegmentExact, ConstantRateTurnIsACircleArc) {
  // Quarter circle from north to east at 60 m/s in 30 s: radius v / omega.
  const double omega = deg_to_rad(90) / 30.0, radius = 60 / omega;
  const SegmentIntegral r = integrate_exact(Segment{60, 60, 0, 0, 0, deg_to_rad(90), 30});
  EXPECT_NEAR(r.displacement_m.x, radius, 1e-9);
  EXPECT_NEAR(r.displacement_m.y, radius, 1e-9);
  EXPECT_NEAR(r.path_m, 60 * 30, 1e-9);
}

TEST(SegmentExact, FullCircleReturnsToTheStart) {
  const SegmentIntegral r = integrate_exact(Segment{50, 50, 0, 0, deg_to_rad(-5), deg_to_rad(355), 120});
  EXPECT_NEAR(r.displacement_m.x, 0.0, 1e-9);
  EXPECT_NEAR(r.displacement_m.y, 0.0, 1e-9);
  EXPECT_NEAR(r.path_m, 6000, 1e-9);
}

TEST(SegmentExact, LeftTurnMirrorsRightTurn) {
  const SegmentIntegral right = integrate_exact(Segment{30, 55, 1, 4, 0, deg_to_rad(135), 200});
  const SegmentIntegral left = integrate_exact(Segment{30, 55, 1, 4, 0, deg_to_rad(-135), 200});
  EXPECT_NEAR(left.displacement_m.x, right.displacement_m.x, 1e-9);
  EXPECT_NEAR(left.displacement_m.y, -right.displacement_m.y, 1e-9);
  EXPECT_NEAR(left.path_m, right.path_m, 1e-9);
}

TEST(SegmentExact, VerticalSpeedThroughZeroCountsBothHalvesOfThePath) {
  // Hovering climb reversal: |w| integrates to two triangles.
  const SegmentIntegral r = integrate_exact(Segment{0, 0, -10, 10, 0, 0, 10});
  EXPECT_NEAR(r.displacement_m.z, 0.0, 1e-12);
  EXPECT_NEAR(r.path_m, 50.0, 1e-9);
}

TEST(SegmentExact, AgreesWithBruteForceOnGeneralSegments) {
  // Small, moderate and large heading changes, both signs; speeds changing; climbs/descents.
  const Segment cases[] = {
      {27.8, 33.3, 0, 7.6, deg_to_rad(-5), deg_to_rad(-45), 141},
      {33.3, 27.8, 7.6, 3.4, deg_to_rad(-45), deg_to_rad(-135), 195},
      {30.7, 27.8, 0.15, -1.44, deg_to_rad(-180), deg_to_rad(-360), 393},
      {69.4, 40.4, 6.9, 1.4, deg_to_rad(-90), deg_to_rad(90), 360},
      {40.0, 41.0, 0, 0, deg_to_rad(10), deg_to_rad(10.0001), 300},  // nearly straight: series
      {10.0, 90.0, -3, 3, deg_to_rad(0), deg_to_rad(1080), 600},     // three full turns
  };
  for (const Segment& s : cases) {
    const SegmentIntegral exact = integrate_exact(s), brute = brute_force(s);
    const double scale = brute.path_m;
    EXPECT_NEAR(exact.displacement_m.x, brute.displacement_m.x, 1e-9 * scale);
    EXPECT_NEAR(exact.displacement_m.y, brute.displacement_m.y, 1e-9 * scale);
    EXPECT_NEAR(exact.displacement_m.z, brute.displacement_m.z, 1e-9 * scale);
    EXPECT_NEAR(exact.path_m, brute.path_m, 1e-9 * scale);
    EXPECT_NEAR(exact.tas_squared_integral, brute.tas_squared_integral, 1e-9 * brute.tas_squared_integral);
  }
}

TEST(SegmentExact, SeriesAndClosedFormAgreeAtTheSwitchOver) {
  // moment1 switches from series to closed form at |u| = 0.5 and moment0 at 1e-4.
  for (double u : {0.4999999, 0.5000001, 0.99e-4, 1.01e-4}) {
    const SegmentIntegral a = integrate_exact(Segment{20, 80, 0, 0, 0.3, 0.3 + u, 100});
    const SegmentIntegral b = brute_force(Segment{20, 80, 0, 0, 0.3, 0.3 + u, 100}, 200000);
    EXPECT_NEAR(a.displacement_m.x, b.displacement_m.x, 1e-8 * b.path_m) << "u = " << u;
    EXPECT_NEAR(a.displacement_m.y, b.displacement_m.y, 1e-8 * b.path_m) << "u = " << u;
  }
}

TEST(SegmentExact, TheSeriesAgreesWithBruteForceBelowTheSwitchOver) {
  // The series of moment1 stops once its terms no longer change the sums.
  for (double u : {1e-3, 1e-2, 0.05, 0.1, 0.2, 0.3, 0.45, -0.01, -0.3}) {
    const SegmentIntegral a = integrate_exact(Segment{20, 80, 0, 0, 0.3, 0.3 + u, 100});
    const SegmentIntegral b = brute_force(Segment{20, 80, 0, 0, 0.3, 0.3 + u, 100}, 200000);
    EXPECT_NEAR(a.displacement_m.x, b.displacement_m.x, 1e-8 * b.path_m) << "u = " << u;
    EXPECT_NEAR(a.displacement_m.y, b.displacement_m.y, 1e-8 * b.path_m) << "u = " << u;
  }
}

// The segments of a plan, in turn and repeated: the closed form keeps the last start heading's
// cosine and sine, which must not change any result.
TEST(SegmentExact, ResultsDoNotDependOnTheSegmentBefore) {
  const Segment cases[] = {
      {27.8, 33.3, 0, 7.6, deg_to_rad(-5), deg_to_rad(-45), 141},
      {33.3, 27.8, 7.6, 3.4, deg_to_rad(-45), deg_to_rad(-135), 195},
      {40.0, 41.0, 0, 0, deg_to_rad(10), deg_to_rad(10.0001), 300},
      {40.0, 41.0, 0, 0, 0.0, 0.2, 30},
  };
  std::vector<Vec3> forward, backward;
  for (const Segment& s : cases) forward.push_back(integrate_exact(s).displacement_m);
  for (auto s = std::rbegin(cases); s != std::rend(cases); ++s) backward.push_back(integrate_exact(*s).displacement_m);
  for (std::size_t i = 0; i < forward.size(); ++i) {
    const Vec3& b = backward[forward.size() - 1 - i];
    EXPECT_EQ(forward[i].x, b.x) << i;
    EXPECT_EQ(forward[i].y, b.y) << i;
  }
}

TEST(SegmentExact, ExactDisplacementIsIntegrateExactsToTheBit) {
  for (double u : {0.0, 1e-9, 0.99e-4, 1.01e-4, 0.01, 0.4999999, 0.5000001, 2.0, -3.0, 20.0}) {
    const Segment s{20, 80, -2, 3, 0.3, 0.3 + u, 100};
    const Vec3 d = exact_displacement(s), e = integrate_exact(s).displacement_m;
    EXPECT_EQ(d.x, e.x) << "u = " << u;
    EXPECT_EQ(d.y, e.y) << "u = " << u;
    EXPECT_EQ(d.z, e.z) << "u = " << u;
  }
}

// The track fit flies segments that differ in their speeds alone with the headings' moments
// taken once: the same bits as each flown on its own, across the series' switches.
TEST(SegmentExact, SegmentsOfOtherSpeedsShareTheHeadingsMomentsToTheBit) {
  for (double u : {0.0, 1e-9, 0.99e-4, 1.01e-4, 0.01, 0.4999999, 0.5000001, 2.0, -3.0, 20.0}) {
    const Segment s{20, 80, -2, 3, 0.3, 0.3 + u, 100}, t{35.5, 12.25, 4, -1, 0.3, 0.3 + u, 100};
    const auto [ds, dt] = exact_displacements(s, t);
    const Vec3 alone = exact_displacement(t), with_s = exact_displacement(t, heading_moments(s));
    EXPECT_EQ(ds.x, exact_displacement(s).x) << "u = " << u;
    EXPECT_EQ(ds.y, exact_displacement(s).y) << "u = " << u;
    for (const Vec3& d : {dt, with_s}) {
      EXPECT_EQ(d.x, alone.x) << "u = " << u;
      EXPECT_EQ(d.y, alone.y) << "u = " << u;
      EXPECT_EQ(d.z, alone.z) << "u = " << u;
    }
  }
  // Straight (u = 0): the mean speed times the duration along the heading, (35.5 + 12.25) / 2 * 100.
  const Vec3 straight = exact_displacement(Segment{35.5, 12.25, 4, -1, 0.3, 0.3, 100});
  EXPECT_NEAR(std::hypot(straight.x, straight.y), 2387.5, 1e-9);
  EXPECT_NEAR(std::atan2(straight.y, straight.x), 0.3, 1e-12);
  EXPECT_NEAR(straight.z, 150.0, 1e-12);
}

TEST(SegmentExact, SubSegmentsAddUpToTheWhole) {
  const Segment s{27.8, 33.3, 0, 7.6, deg_to_rad(-5), deg_to_rad(-45), 141};
  const SegmentIntegral whole = integrate_exact(s);
  SegmentIntegral sum{};
  for (int i = 0; i < 7; ++i) {
    const SegmentIntegral part = integrate_exact(sub_segment(s, s.duration_s * i / 7, s.duration_s * (i + 1) / 7));
    sum.displacement_m.x += part.displacement_m.x;
    sum.displacement_m.y += part.displacement_m.y;
    sum.path_m += part.path_m;
  }
  EXPECT_NEAR(sum.displacement_m.x, whole.displacement_m.x, 1e-9);
  EXPECT_NEAR(sum.displacement_m.y, whole.displacement_m.y, 1e-9);
  EXPECT_NEAR(sum.path_m, whole.path_m, 1e-9);
}

}  // namespace
}  // namespace gyropanel
