// The directional gyro: earth-rate drift, mechanical drift, setting it, a spun-down gyro.
#include "gyropanel/model/instrument_models/heading_gyro.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/test_constants.hpp"

namespace gyropanel::instrument_models {
namespace {

using test::kPi;
constexpr double kDt = 0.05;

double drift_after(double hours, double latitude_deg, const RealInstrumentParams& p) {
  HeadingGyroState s;
  const HeadingGyroInputs in{1.0, latitude_deg, 0.0, kDt};
  for (int i = 0; i < int(std::lround(hours * 3600.0 / kDt)); ++i) heading_gyro_step(s, p, in);
  return s.err_deg;
}

TEST(HeadingGyro, DriftsAtMinus15Point04DegreesPerHourTimesSinLatitude) {
  RealInstrumentParams p;
  p.hi_mechanical_drift_dph = 0.0;
  EXPECT_NEAR(drift_after(1.0, 45.0, p), -15.04 * std::sin(45.0 * kPi / 180.0), 1e-3);
  EXPECT_NEAR(drift_after(1.0, 45.0, p), -kEarthRate_dph * std::sin(45.0 * kPi / 180.0), 1e-7);
  EXPECT_NEAR(drift_after(0.5, 90.0, p), -0.5 * kEarthRate_dph, 1e-7);
}

TEST(HeadingGyro, DriftsTheOtherWayInTheSouthernHemisphereAndNotAtTheEquator) {
  RealInstrumentParams p;
  p.hi_mechanical_drift_dph = 0.0;
  EXPECT_NEAR(drift_after(1.0, -30.0, p), kEarthRate_dph * 0.5, 1e-7);
  EXPECT_NEAR(drift_after(1.0, 0.0, p), 0.0, 1e-12);
}

TEST(HeadingGyro, AddsItsMechanicalDrift) {
  RealInstrumentParams p;
  p.hi_mechanical_drift_dph = 3.0;
  EXPECT_NEAR(drift_after(1.0, 0.0, p), 3.0, 1e-7);
}

TEST(HeadingGyro, ReadsTheMagneticHeadingPlusItsErrorAfterItIsSet) {
  HeadingGyroState s;
  heading_gyro_set(s, 350.0, 10.0);
  EXPECT_NEAR(s.err_deg, -20.0, 1e-12);
  EXPECT_NEAR(heading_gyro_read_deg(s, 10.0), 350.0, 1e-12);
  EXPECT_NEAR(heading_gyro_read_deg(s, 90.0), 70.0, 1e-12);  // and turns with the aircraft
}

TEST(HeadingGyro, BelowItsStickSpinIsDraggedRoundWithTheCase) {
  const RealInstrumentParams p;  // stick spin 0.9: at 0.45 half the turn is lost
  HeadingGyroState s;
  s.spin = 0.45;
  const HeadingGyroInputs in{0.45, 0.0, 3.0, kDt};
  for (int i = 0; i < 200; ++i) heading_gyro_step(s, p, in);  // 10 s of a standard-rate turn
  const double wander_deg = (p.hi_mechanical_drift_dph / 3600.0 + p.hi_underspin_wander_dpm / 60.0 * 0.55) * 10.0;
  EXPECT_NEAR(s.err_deg, -0.5 * 3.0 * 10.0 + wander_deg, 1e-9);
}

TEST(HeadingGyro, SpinsDownWithoutSuction) {
  const RealInstrumentParams p;
  HeadingGyroState s;
  for (int i = 0; i < 2000; ++i) heading_gyro_step(s, p, {0.0, 0.0, 0.0, kDt});
  EXPECT_NEAR(s.spin, 1.0 - p.gyro_spin_down_per_s * 100.0, 1e-9);
}

}  // namespace
}  // namespace gyropanel::instrument_models
