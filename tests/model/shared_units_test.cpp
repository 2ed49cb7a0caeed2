// The one Vec3, the angle wraps and the number formatter that every layer shares.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "gyropanel/model/angles.hpp"
#include "gyropanel/model/number_text.hpp"
#include "gyropanel/model/vec3.hpp"

namespace gyropanel {
namespace {

TEST(Vec3, ArithmeticAgreesWithComponentFormulas) {
  const Vec3 a{1.0, -2.0, 3.0}, b{0.5, 4.0, -1.5};
  EXPECT_EQ(a + b, (Vec3{1.5, 2.0, 1.5}));
  EXPECT_EQ(a - b, (Vec3{0.5, -6.0, 4.5}));
  EXPECT_EQ(2.0 * a, (Vec3{2.0, -4.0, 6.0}));
  EXPECT_EQ(a * 2.0, 2.0 * a);
  EXPECT_EQ(a / 2.0, (Vec3{0.5, -1.0, 1.5}));
  EXPECT_EQ(-a, (Vec3{-1.0, 2.0, -3.0}));
  EXPECT_DOUBLE_EQ(dot(a, b), 0.5 - 8.0 - 4.5);
  EXPECT_DOUBLE_EQ(norm(Vec3{3.0, 4.0, 12.0}), 13.0);
  EXPECT_DOUBLE_EQ(distance_m(a, b), norm(a - b));
}

TEST(Vec3, CrossProductIsRightHandedAndNormalToBothFactors) {
  EXPECT_EQ(cross(Vec3{1, 0, 0}, Vec3{0, 1, 0}), (Vec3{0, 0, 1}));  // north x east = down in NED
  const Vec3 a{0.3, -1.2, 2.5}, b{-4.0, 0.7, 1.1};
  const Vec3 c = cross(a, b);
  EXPECT_NEAR(dot(c, a), 0.0, 1e-12);
  EXPECT_NEAR(dot(c, b), 0.0, 1e-12);
  EXPECT_EQ(cross(b, a), -c);
}

TEST(Angles, Wrap180FoldsIntoMinus180To180) {
  EXPECT_DOUBLE_EQ(wrap_180(0.0), 0.0);
  EXPECT_DOUBLE_EQ(wrap_180(190.0), -170.0);
  EXPECT_DOUBLE_EQ(wrap_180(-190.0), 170.0);
  EXPECT_DOUBLE_EQ(wrap_180(180.0), -180.0);  // the half-open end
  EXPECT_DOUBLE_EQ(wrap_180(540.0), -180.0);
  EXPECT_DOUBLE_EQ(wrap_180(-725.0), -5.0);
}

TEST(Angles, Wrap180AndWrap360DifferByWholeTurnsOnly) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> any(-5000.0, 5000.0);
  for (int i = 0; i < 1000; ++i) {
    const double d = any(rng);
    const double a = wrap_180(d), b = wrap_360(d);
    EXPECT_GE(a, -180.0);
    EXPECT_LT(a, 180.0);
    const double turns = (b - a) / 360.0;
    EXPECT_NEAR(turns, std::round(turns), 1e-9) << d;
    EXPECT_NEAR(std::remainder(a - d, 360.0), 0.0, 1e-9) << d;
  }
}

double read_back(const std::string& text) {
  double v = std::numeric_limits<double>::quiet_NaN();
  std::from_chars(text.data(), text.data() + text.size(), v);
  return v;
}

TEST(NumberText, WritesPlainDecimalsAndNeverMinusZero) {
  EXPECT_EQ(number_text(1000.0), "1000");
  EXPECT_EQ(number_text(600.0), "600");
  EXPECT_EQ(number_text(0.1), "0.1");
  EXPECT_EQ(number_text(-12.5), "-12.5");
  EXPECT_EQ(number_text(-0.0), "0");
  EXPECT_EQ(number_text(std::nan("")), "nan");
  EXPECT_EQ(number_text(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(number_text(1e300), "1e+300");  // too long in plain decimals
}

TEST(NumberText, ReadsBackAsTheSameDouble) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-30, 30);
  for (int i = 0; i < 2000; ++i) {
    const double v = std::ldexp(mantissa(rng), exponent(rng));
    EXPECT_EQ(read_back(number_text(v)), v) << number_text(v);
  }
  EXPECT_EQ(read_back(number_text(0.1 + 0.2)), 0.1 + 0.2);  // 0.30000000000000004
}

TEST(NumberText, RoundsToAtMostTheDecimalsAskedAndTrimsZeros) {
  EXPECT_EQ(number_text(12.5, 3), "12.5");
  EXPECT_EQ(number_text(3.0, 3), "3");
  EXPECT_EQ(number_text(0.93333333, 3), "0.933");
  EXPECT_EQ(number_text(-0.0004, 3), "0");  // rounds to -0.000: written as 0
  EXPECT_EQ(number_text(1234.5678, 0), "1235");
  EXPECT_EQ(number_text(std::numeric_limits<double>::infinity(), 2), "inf");
}

TEST(NumberText, FixedTextKeepsItsDecimalsAndDropsTheSignOfAZero) {
  EXPECT_EQ(fixed_text(12.5, 2), "12.50");
  EXPECT_EQ(fixed_text(2.5, 0), "2");  // printf's rounding, half to even
  EXPECT_EQ(fixed_text(-0.04, 1), "0.0");
  EXPECT_EQ(fixed_text(-0.06, 1), "-0.1");
  EXPECT_EQ(fixed_text(1.0, 40), "1.000000000000");  // at most 12 decimals
}

}  // namespace
}  // namespace gyropanel
