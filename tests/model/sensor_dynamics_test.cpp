// The shared first-order lag and gyro spin, against their closed forms.
#include "gyropanel/model/instrument_models/sensor_dynamics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gyropanel::instrument_models {
namespace {

constexpr double kStep_s = 0.05;

double lag_for(double seconds, double x, double u, double tau) {
  for (int i = 0; i < int(std::lround(seconds / kStep_s)); ++i) x = lag(x, u, kStep_s, tau);
  return x;
}

TEST(FirstOrderLag, Reaches63PercentOfAConstantInputAfterOneTimeConstant) {
  EXPECT_NEAR(lag_for(2.0, 0.0, 10.0, 2.0), 10.0 * (1.0 - std::exp(-1.0)), 1e-12);
  EXPECT_NEAR(lag_for(6.0, 0.0, 10.0, 2.0), 10.0 * (1.0 - std::exp(-3.0)), 1e-12);
}

TEST(FirstOrderLag, IsExactForAConstantInputWhateverTheStep) {
  const double one_step = lag(4.0, -6.0, 3.0, 1.5);
  EXPECT_NEAR(one_step, -6.0 + 10.0 * std::exp(-2.0), 1e-12);
  EXPECT_NEAR(lag_for(3.0, 4.0, -6.0, 1.5), one_step, 1e-12);
}

TEST(FirstOrderLag, WithoutATimeConstantFollowsAtOnce) {
  EXPECT_EQ(lag(1.0, 7.0, kStep_s, 0.0), 7.0);
  EXPECT_EQ(lag(1.0, 7.0, kStep_s, -1.0), 7.0);
}

TEST(FirstOrderLag, AZeroLengthStepChangesNothing) { EXPECT_EQ(lag(1.0, 7.0, 0.0, 2.0), 1.0); }

double spin_for(double seconds, double spin, double power, const RealInstrumentParams& p) {
  for (int i = 0; i < int(std::lround(seconds / kStep_s)); ++i) spin = spin_toward(spin, power, kStep_s, p);
  return spin;
}

TEST(GyroSpin, SpinsUpAtTheSpinUpRateTimesThePowerAndStopsAtIt) {
  const RealInstrumentParams p;
  EXPECT_NEAR(spin_for(1.0, 0.0, 1.0, p), p.gyro_spin_up_per_s * 1.0, 1e-12);  // 0.25 after 1 s
  EXPECT_NEAR(spin_for(2.0, 0.0, 0.5, p), p.gyro_spin_up_per_s * 0.5 * 2.0, 1e-12);
  EXPECT_EQ(spin_for(10.0, 0.0, 1.0, p), 1.0);  // full after 4 s, and never past it
  EXPECT_EQ(spin_for(20.0, 0.0, 0.6, p), 0.6);
}

TEST(GyroSpin, SpinsDownAtTheSpinDownRateWithoutPower) {
  const RealInstrumentParams p;
  EXPECT_NEAR(spin_for(100.0, 1.0, 0.0, p), 1.0 - p.gyro_spin_down_per_s * 100.0, 1e-9);  // half in 100 s
  EXPECT_EQ(spin_for(300.0, 1.0, 0.0, p), 0.0);
}

TEST(GyroSpin, SpinsDownToAPartialPowerAndStaysThere) {
  const RealInstrumentParams p;
  EXPECT_NEAR(spin_for(20.0, 1.0, 0.5, p), 1.0 - p.gyro_spin_down_per_s * 20.0, 1e-9);
  EXPECT_EQ(spin_for(200.0, 1.0, 0.5, p), 0.5);
}

}  // namespace
}  // namespace gyropanel::instrument_models
