// The attitude indicator's erection, tumble, cage and under-spin error.
#include "gyropanel/model/instrument_models/attitude_gyro.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/test_constants.hpp"

namespace gyropanel::instrument_models {
namespace {

using test::kG, test::kPi;
const Vec3 kLevel1g{0.0, 0.0, -kG};  // straight and level: the specific force is 1 g up

AttitudeGyroInputs level(double dt_s = 0.05) { return {0.0, 0.0, kLevel1g, 1.0, dt_s}; }

void hold(AttitudeGyroState& s, const RealInstrumentParams& p, const AttitudeGyroInputs& in, double seconds) {
  for (int i = 0; i < int(std::lround(seconds / in.dt_s)); ++i) attitude_gyro_step(s, p, in);
}

TEST(AttitudeGyro, ErectsAtTheRateLimitWhenFarFromTheVertical) {
  const RealInstrumentParams p;  // 2.5 deg/min at most
  AttitudeGyroState s;
  s.err_roll_deg = 10.0;
  s.err_pitch_deg = -6.0;
  hold(s, p, level(), 60.0);
  EXPECT_NEAR(s.err_roll_deg, 10.0 - 2.5, 1e-9);
  EXPECT_NEAR(s.err_pitch_deg, -6.0 + 2.5, 1e-9);
  EXPECT_NEAR(attitude_gyro_read(s, p, 0.0, 0.0).roll_deg, 7.5, 1e-9);
}

TEST(AttitudeGyro, ErectsProportionallyBelowTheRateLimit) {
  const RealInstrumentParams p;  // tau 30 s: below 1.25 deg of error the rate is error / tau
  AttitudeGyroState s;
  s.err_roll_deg = 1.0;
  hold(s, p, level(), 30.0);
  EXPECT_NEAR(s.err_roll_deg, std::exp(-1.0), 2e-3);  // Euler steps of a 30 s lag
}

TEST(AttitudeGyro, ErectsSlowerAtPartialSuction) {
  const RealInstrumentParams p;
  AttitudeGyroState s;
  s.err_roll_deg = 10.0;
  AttitudeGyroInputs in = level();
  in.suction = 0.5;
  hold(s, p, in, 60.0);  // the spin falls toward 0.5 slowly; the rate is 2.5 x min(spin, 0.5)
  EXPECT_NEAR(s.err_roll_deg, 10.0 - 1.25, 1e-9);
}

TEST(AttitudeGyro, LeansTowardTheApparentVerticalInACoordinatedTurn) {
  const RealInstrumentParams p;
  const double bank = 20.0;
  AttitudeGyroState s;
  // In a coordinated turn the apparent vertical is the aircraft's own: it erects toward
  // wings level, so the roll error grows toward -bank at the rate limit.
  const Vec3 f{0.0, 0.0, -kG / std::cos(bank * kPi / 180.0)};
  hold(s, p, {bank, 0.0, f, 1.0, 0.05}, 60.0);
  EXPECT_NEAR(s.err_roll_deg, -2.5, 1e-9);
  EXPECT_NEAR(attitude_gyro_read(s, p, bank, 0.0).roll_deg, bank - 2.5, 1e-9);
}

TEST(AttitudeGyro, TumblesWhenTheBankCrossesTheLimitAndOnlyThen) {
  const RealInstrumentParams p;  // 110 deg
  AttitudeGyroState s = attitude_gyro_start(p, 100.0, 0.0);
  attitude_gyro_step(s, p, {100.0, 0.0, kLevel1g, 1.0, 0.0});
  EXPECT_FALSE(s.tumbled);
  attitude_gyro_step(s, p, {111.0, 0.0, kLevel1g, 1.0, 0.0});
  EXPECT_TRUE(s.tumbled);
  EXPECT_NEAR(s.err_roll_deg, p.ai_tumble_roll_kick_deg, 1e-9);
  EXPECT_NEAR(s.err_pitch_deg, p.ai_tumble_pitch_kick_deg, 1e-9);
  attitude_gyro_step(s, p, {120.0, 0.0, kLevel1g, 1.0, 0.0});  // still beyond: no second kick
  EXPECT_NEAR(s.err_roll_deg, p.ai_tumble_roll_kick_deg, 1e-9);
}

TEST(AttitudeGyro, StartingBeyondTheLimitDoesNotTumbleIt) {
  const RealInstrumentParams p;
  AttitudeGyroState s = attitude_gyro_start(p, 0.0, 75.0);
  EXPECT_TRUE(s.beyond_limits);
  attitude_gyro_step(s, p, {0.0, 75.0, kLevel1g, 1.0, 0.0});
  EXPECT_FALSE(s.tumbled);
}

TEST(AttitudeGyro, TumblesWhenThePitchCrossesTheLimitNoseDownToo) {
  const RealInstrumentParams p;  // 70 deg
  AttitudeGyroState s;
  attitude_gyro_step(s, p, {-5.0, -71.0, kLevel1g, 1.0, 0.0});
  EXPECT_TRUE(s.tumbled);
  EXPECT_NEAR(s.err_roll_deg, -p.ai_tumble_roll_kick_deg, 1e-9);
  EXPECT_NEAR(s.err_pitch_deg, -p.ai_tumble_pitch_kick_deg, 1e-9);
}

TEST(AttitudeGyro, ATumbledGyroReErectsAtItsFasterRateUntilNearlyErect) {
  const RealInstrumentParams p;  // 15 deg/min after a tumble
  AttitudeGyroState s;
  s.tumbled = true;
  s.err_roll_deg = 30.0;
  hold(s, p, level(), 60.0);
  EXPECT_NEAR(s.err_roll_deg, 15.0, 1e-9);
  EXPECT_TRUE(s.tumbled);
  // Rate-limited down to 7.5 deg (30 s more), then proportional (tau 30 s) below 2 deg (40 s).
  hold(s, p, level(), 90.0);
  EXPECT_FALSE(s.tumbled);  // within 2 deg of erect
  EXPECT_LT(std::abs(s.err_roll_deg), 2.0);
}

TEST(AttitudeGyro, CagedReadsLevelAndUncagedStartsErectToTheAttitudeOfThatMoment) {
  const RealInstrumentParams p;
  AttitudeGyroState s;
  s.tumbled = true;
  s.err_roll_deg = 40.0;
  attitude_gyro_cage(s);
  EXPECT_FALSE(s.tumbled);
  const AttitudeGyroReading caged = attitude_gyro_read(s, p, 30.0, 10.0);
  EXPECT_EQ(caged.roll_deg, 0.0);
  EXPECT_EQ(caged.pitch_deg, 0.0);
  attitude_gyro_uncage(s, 30.0, 10.0);
  EXPECT_FALSE(s.caged);
  const AttitudeGyroReading uncaged = attitude_gyro_read(s, p, 30.0, 10.0);
  EXPECT_NEAR(uncaged.roll_deg, 0.0, 1e-12);
  EXPECT_NEAR(uncaged.pitch_deg, 0.0, 1e-12);
  EXPECT_NEAR(attitude_gyro_read(s, p, 35.0, 12.0).roll_deg, 5.0, 1e-12);  // then follows the aircraft
}

TEST(AttitudeGyro, UnderSpinAddsFlightGearsErrorBelowItsSpin) {
  const RealInstrumentParams p;  // below spin 0.8: ((0.8 - spin) / 0.8)^2 x 40 deg roll, 12 pitch
  AttitudeGyroState s;
  s.spin = 0.4;
  const AttitudeGyroReading r = attitude_gyro_read(s, p, 0.0, 0.0);
  EXPECT_NEAR(r.roll_deg, 0.25 * 40.0, 1e-12);
  EXPECT_NEAR(r.pitch_deg, 0.25 * 12.0, 1e-12);
  s.spin = 0.9;
  EXPECT_EQ(attitude_gyro_read(s, p, 0.0, 0.0).roll_deg, 0.0);
}

TEST(AttitudeGyro, ReadsRollInMinus180To180AndPitchClampedTo90) {
  const RealInstrumentParams p;
  AttitudeGyroState s;
  s.err_roll_deg = 20.0;
  s.err_pitch_deg = 30.0;
  EXPECT_NEAR(attitude_gyro_read(s, p, 170.0, 0.0).roll_deg, -170.0, 1e-9);
  EXPECT_EQ(attitude_gyro_read(s, p, 160.0, 0.0).roll_deg, 180.0);
  EXPECT_EQ(attitude_gyro_read(s, p, 0.0, 70.0).pitch_deg, 90.0);
}

}  // namespace
}  // namespace gyropanel::instrument_models
