// Axis geometry: 1-2-5 ticks, decade ticks, labels, value <-> pixel mapping.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>
#include <set>

#include "gyropanel/views/axis.hpp"

namespace gyropanel::views {
namespace {

double mantissa(double step) { return step / std::pow(10.0, std::floor(std::log10(step) + 1e-9)); }

// Every property a linear tick set must have over [lo, hi].
void expect_good_linear_ticks(double lo, double hi, int target) {
  SCOPED_TRACE(testing::Message() << "[" << lo << ", " << hi << "] target " << target);
  const TickSet ts = linear_ticks(lo, hi, target);
  ASSERT_GT(ts.step, 0.0);
  const double m = mantissa(ts.step);
  EXPECT_TRUE(std::fabs(m - 1) < 1e-9 || std::fabs(m - 2) < 1e-9 || std::fabs(m - 5) < 1e-9) << m;
  ASSERT_GE(ts.major.size(), 2u);
  EXPECT_LE(ts.major.size(), std::size_t(2.5 * target) + 2);
  std::set<std::string> labels;
  for (std::size_t i = 0; i < ts.major.size(); ++i) {
    const Tick& t = ts.major[i];
    EXPECT_GE(t.value, std::min(lo, hi) - 1e-9 * ts.step);
    EXPECT_LE(t.value, std::max(lo, hi) + 1e-9 * ts.step);
    // On the grid of the step, and exactly one step apart.
    EXPECT_NEAR(t.value / ts.step, std::round(t.value / ts.step), 1e-6);
    if (i > 0) {
      EXPECT_NEAR(t.value - ts.major[i - 1].value, ts.step, ts.step * 1e-6);
    }
    // The label reads back as the value, and no two labels are the same.
    EXPECT_NEAR(std::strtod(t.label.c_str(), nullptr), t.value, ts.step * 1e-6) << t.label;
    EXPECT_NE(t.label.rfind("-0", 0) == 0 && t.value == 0.0, true) << t.label;
    labels.insert(t.label);
  }
  EXPECT_EQ(labels.size(), ts.major.size());
  for (double v : ts.minor) {
    EXPECT_GT(std::fabs(v / ts.step - std::round(v / ts.step)), 1e-6) << "minor on a major: " << v;
    EXPECT_GE(v, std::min(lo, hi) - 1e-9 * ts.step);
    EXPECT_LE(v, std::max(lo, hi) + 1e-9 * ts.step);
  }
}

TEST(NiceStep, IsOneTwoOrFiveTimesAPowerOfTenNearTheTarget) {
  for (double span : {1.0, 3.0, 7.0, 9.99, 10.0, 0.003, 12345.0, 1e12, 4.2e-8}) {
    for (int target : {2, 5, 6, 10}) {
      const double s = nice_step(span, target);
      const double m = mantissa(s);
      EXPECT_TRUE(std::fabs(m - 1) < 1e-9 || std::fabs(m - 2) < 1e-9 || std::fabs(m - 5) < 1e-9) << span;
      const double divisions = span / s;
      EXPECT_GE(divisions, target / 2.5) << span << " " << target;
      EXPECT_LE(divisions, target * 2.5) << span << " " << target;
    }
  }
  EXPECT_EQ(nice_step(0.0, 5), 0.0);
  EXPECT_EQ(nice_step(-1.0, 5), 0.0);
  EXPECT_EQ(nice_step(std::nan(""), 5), 0.0);
}

TEST(LinearTicks, AreRoundAndCoverTinyHugeNegativeAndNarrowRanges) {
  expect_good_linear_ticks(0, 10, 5);
  expect_good_linear_ticks(0, 1, 6);
  expect_good_linear_ticks(-3.7, 12.2, 6);
  expect_good_linear_ticks(-1e6, -1e5, 6);          // all negative
  expect_good_linear_ticks(1e-9, 3e-9, 6);          // tiny
  expect_good_linear_ticks(0, 1e12, 6);             // huge
  expect_good_linear_ticks(123456.7, 123456.9, 4);  // narrow, far from zero
  expect_good_linear_ticks(12.2, -3.7, 6);          // reversed bounds
  expect_good_linear_ticks(-0.0004, 0.0003, 8);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> exp10(-8, 10), u(-1, 1);
  for (int i = 0; i < 200; ++i) {
    const double scale = std::pow(10.0, exp10(rng));
    const double a = u(rng) * scale, b = a + std::fabs(u(rng)) * scale + scale * 1e-3;
    expect_good_linear_ticks(a, b, 2 + i % 9);
  }
}

TEST(LinearTicks, ZeroIsLabelledWithoutASign) {
  for (double lo : {-1.0, -1e-6, -3.0e7}) {
    const TickSet ts = linear_ticks(lo, -lo * 0.7, 4);
    bool found = false;
    for (const Tick& t : ts.major)
      if (t.value == 0.0) {
        found = true;
        EXPECT_EQ(t.label.find('-'), std::string::npos) << t.label;
        EXPECT_EQ(std::strtod(t.label.c_str(), nullptr), 0.0);
      }
    EXPECT_TRUE(found) << lo;
  }
  const TickSet halves = linear_ticks(-1.0, 1.0, 4);  // -1, -0.5, 0, 0.5, 1
  ASSERT_EQ(halves.major.size(), 5u);
  EXPECT_EQ(halves.major[2].label, "0.0");  // with the decimals of its neighbours
  EXPECT_EQ(halves.major[1].label, "-0.5");
}

TEST(LinearTicks, ZeroWidthRangeGetsOneTickAtTheValue) {
  for (double v : {0.0, 5.0, -3200.0, 1e-7}) {
    const TickSet ts = linear_ticks(v, v, 6);
    ASSERT_EQ(ts.major.size(), 1u) << v;
    EXPECT_EQ(ts.major[0].value, v);
    EXPECT_NEAR(std::strtod(ts.major[0].label.c_str(), nullptr), v, std::fabs(v) * 1e-3 + 1e-12);
  }
}

// Values that differ by rounding only (an RK4 study's positions at large n_p): a step that fine
// would be below the doubles' resolution, and stepping through its multiples never ended.
TEST(LinearTicks, ARangeOfRoundingNoiseIsOneValue) {
  for (double v : {21752.9, -3.5e6, 1e-7}) {
    const double hi = v + std::fabs(v) * 3e-15;
    const TickSet ts = linear_ticks(v, hi, 6);
    ASSERT_EQ(ts.major.size(), 1u) << v;
    EXPECT_NEAR(ts.major[0].value, v, std::fabs(v) * 1e-14);
    const Range r = padded_range(v, hi, 0.05);
    EXPECT_NEAR(r.span(), 0.2 * std::fabs(v), 1e-6 * std::fabs(v)) << v;  // as for one value
  }
  // Still ticks where the values differ by far more than rounding.
  EXPECT_GE(linear_ticks(21752.9, 21752.9 + 1e-6, 6).major.size(), 2u);
}

TEST(LinearTicks, NonFiniteBoundsGiveNoTicks) {
  EXPECT_TRUE(linear_ticks(std::nan(""), 1.0).major.empty());
  EXPECT_TRUE(linear_ticks(0.0, INFINITY).major.empty());
}

TEST(LogTicks, DecadesForTheSeedsStepSweep) {
  const TickSet ts = log_ticks(1, 3000);
  std::vector<double> majors;
  for (const Tick& t : ts.major) majors.push_back(t.value);
  EXPECT_EQ(majors, (std::vector<double>{1, 10, 100, 1000}));
  EXPECT_EQ(ts.major[0].label, "1");
  EXPECT_EQ(ts.major[3].label, "1000");
  // 2..9 of every decade, up to 3000, never on a decade.
  EXPECT_EQ(ts.minor.size(), 8u * 3 + 2);
  for (double v : ts.minor) {
    EXPECT_GE(v, 2.0);
    EXPECT_LE(v, 3000.0);
    EXPECT_GT(std::fabs(std::log10(v) - std::round(std::log10(v))), 1e-6) << v;
  }
}

TEST(LogTicks, WideRangesLabelEveryFewDecades) {
  const TickSet ts = log_ticks(1, 1e12);
  EXPECT_LE(ts.major.size(), 8u);
  EXPECT_GE(ts.major.size(), 4u);
  for (const Tick& t : ts.major) {
    const double k = std::log10(t.value);
    EXPECT_NEAR(k, std::round(k), 1e-9);
    EXPECT_NEAR(std::strtod(t.label.c_str(), nullptr), t.value, t.value * 1e-9) << t.label;
  }
}

TEST(LogTicks, UnderADecadeAlsoLabelsTwosAndFives) {
  const TickSet ts = log_ticks(1.5, 8);
  std::vector<double> majors;
  for (const Tick& t : ts.major) majors.push_back(t.value);
  EXPECT_EQ(majors, (std::vector<double>{2, 5}));
  EXPECT_TRUE(log_ticks(0.0, 10).major.empty());  // log of 0: no ticks
  EXPECT_TRUE(log_ticks(-5, 10).major.empty());
}

TEST(LogTicks, FractionalDecadesAreLabelledWithTheirDecimals) {
  const TickSet ts = log_ticks(0.001, 1);
  ASSERT_EQ(ts.major.size(), 4u);
  EXPECT_EQ(ts.major[0].label, "0.001");
  EXPECT_EQ(ts.major[1].label, "0.01");
  EXPECT_EQ(ts.major[3].label, "1");
}

TEST(TickLabel, DecimalsFollowTheStepAndExponentsForExtremes) {
  EXPECT_EQ(tick_label(0.30000000000000004, 0.1), "0.3");
  EXPECT_EQ(tick_label(-0.0, 1), "0");
  EXPECT_EQ(tick_label(-1e-17, 0.1), "0.0");
  EXPECT_EQ(tick_label(1500, 500), "1500");
  EXPECT_EQ(tick_label(-2.5, 0.5), "-2.5");
  EXPECT_EQ(tick_label(2.5e9, 5e8), "2.5e9");
  EXPECT_EQ(tick_label(1e12, 2e11), "1e12");
  EXPECT_EQ(tick_label(1.25e-7, 5e-9), "1.25e-7");
  EXPECT_EQ(tick_label(-4e-6, 2e-6), "-4e-6");
}

TEST(AxisMap, LinearRoundTripAndDirection) {
  const AxisMap x(-50.0, 150.0, 100.0, 900.0);
  EXPECT_DOUBLE_EQ(x.to_px(-50.0), 100.0);
  EXPECT_DOUBLE_EQ(x.to_px(150.0), 900.0);
  EXPECT_DOUBLE_EQ(x.to_px(50.0), 500.0);
  const AxisMap y(0.0, 10.0, 500.0, 100.0);  // screen y grows down: value up, pixels up
  EXPECT_LT(y.to_px(9.0), y.to_px(1.0));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1e3, 1e3);
  for (int i = 0; i < 1000; ++i) {
    const double v = u(rng);
    EXPECT_NEAR(x.to_value(x.to_px(v)), v, 1e-9);
    EXPECT_NEAR(y.to_value(y.to_px(v)), v, 1e-9);
    EXPECT_NEAR(x.to_px(x.to_value(v)), v, 1e-9);
  }
  EXPECT_DOUBLE_EQ(x.px_per_unit(), 4.0);
  EXPECT_DOUBLE_EQ(y.px_per_unit(), -40.0);
}

TEST(AxisMap, LogRoundTripAndDecadesEquallySpaced) {
  const AxisMap m(1.0, 1000.0, 0.0, 600.0, AxisScale::Log10);
  EXPECT_NEAR(m.to_px(10.0), 200.0, 1e-9);
  EXPECT_NEAR(m.to_px(100.0), 400.0, 1e-9);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> e(-2, 5);
  for (int i = 0; i < 1000; ++i) {
    const double v = std::pow(10.0, e(rng));
    EXPECT_NEAR(m.to_value(m.to_px(v)) / v, 1.0, 1e-12);
  }
  EXPECT_LT(m.to_px(0.0), -1000.0);  // zero is off the axis, far left, not NaN
}

TEST(AxisMap, ZeroWidthRangeMapsToTheMiddle) {
  const AxisMap m(5.0, 5.0, 0.0, 100.0);
  EXPECT_DOUBLE_EQ(m.to_px(5.0), 50.0);
  EXPECT_DOUBLE_EQ(m.to_px(1e9), 50.0);
}

TEST(Ranges, ArePaddedAndAnEmptyRangeIsWidened) {
  Range r = padded_range(5, 5, 0.05);
  EXPECT_DOUBLE_EQ(r.lo, 4.5);
  EXPECT_DOUBLE_EQ(r.hi, 5.5);
  r = padded_range(0, 0, 0.05);
  EXPECT_DOUBLE_EQ(r.lo, -1.0);
  EXPECT_DOUBLE_EQ(r.hi, 1.0);
  r = padded_range(0, 100, 0.1);
  EXPECT_DOUBLE_EQ(r.lo, -10.0);
  EXPECT_DOUBLE_EQ(r.hi, 110.0);
  r = padded_range(10, 1000, 0.5, AxisScale::Log10);
  EXPECT_NEAR(r.lo, 1.0, 1e-9);
  EXPECT_NEAR(r.hi, 10000.0, 1e-6);
  r = nice_range(0.3, 9.7);
  EXPECT_DOUBLE_EQ(r.lo, 0.0);
  EXPECT_DOUBLE_EQ(r.hi, 10.0);
  r = nice_range(-3217.0, -3150.0);
  EXPECT_LE(r.lo, -3217.0);
  EXPECT_GE(r.hi, -3150.0);
}

}  // namespace
}  // namespace gyropanel::views
