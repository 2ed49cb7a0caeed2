// The specific force of a flight path in body axes, against what an accelerometer at the
// aircraft's centre would read.
#include "gyropanel/model/instrument_models/frames.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/test_constants.hpp"

namespace gyropanel::instrument_models {
namespace {

using test::kG, test::kPi, test::rad, test::deg;

TEST(Frames, LevelUnacceleratedFlightFeelsOneGUpwardOnEveryHeading) {
  for (double heading : {0.0, 45.0, 123.0, 270.0}) {
    const Frames f = frames_of({.heading_deg = heading, .v_hor_mps = 50.0});
    EXPECT_NEAR(f.f_body_mps2.x, 0.0, 1e-12);
    EXPECT_NEAR(f.f_body_mps2.y, 0.0, 1e-12);
    EXPECT_NEAR(f.f_body_mps2.z, -kG, 1e-12);
    EXPECT_NEAR(f.f_ned_mps2.z, -kG, 1e-12);
    EXPECT_NEAR(f.x_body.x, std::cos(rad(heading)), 1e-12);  // the nose points along the heading
    EXPECT_NEAR(f.x_body.y, std::sin(rad(heading)), 1e-12);
  }
}

TEST(Frames, CoordinatedTurnHasNoLateralForceAndLoadFactorOverCosBank) {
  const double v = 50.0, rate_dps = 3.0;
  const double bank = deg(std::atan(v * rad(rate_dps) / kG));
  const Frames f = frames_of({.heading_deg = 10.0, .bank_deg = bank, .v_hor_mps = v, .turn_rate_dps = rate_dps});
  EXPECT_NEAR(f.f_body_mps2.y, 0.0, 1e-12);
  EXPECT_NEAR(f.f_body_mps2.z, -kG / std::cos(rad(bank)), 1e-12);
}

TEST(Frames, AWingsLevelTurnPushesToTheOutside) {
  // Turning right without bank: the floor pushes the aircraft right, f_y is + (a - g).
  const Frames f = frames_of({.v_hor_mps = 50.0, .turn_rate_dps = 3.0});
  EXPECT_NEAR(f.f_body_mps2.y, 50.0 * rad(3.0), 1e-12);
}

TEST(Frames, AccelerationAlongTheTrackIsFeltForwardAndClimbingAccelerationDownward) {
  const Frames f = frames_of({.heading_deg = 200.0, .a_hor_mps2 = 1.5, .a_vert_mps2 = 2.0});
  EXPECT_NEAR(f.f_body_mps2.x, 1.5, 1e-12);
  EXPECT_NEAR(f.f_body_mps2.z, -(kG + 2.0), 1e-12);
}

TEST(Frames, NoseUpPitchTiltsGravityBackward) {
  const Frames f = frames_of({.pitch_deg = 10.0});
  EXPECT_NEAR(f.f_body_mps2.x, kG * std::sin(rad(10.0)), 1e-12);
  EXPECT_NEAR(f.f_body_mps2.z, -kG * std::cos(rad(10.0)), 1e-12);
  EXPECT_NEAR(f.x_body.z, -std::sin(rad(10.0)), 1e-12);  // up is -z
}

}  // namespace
}  // namespace gyropanel::instrument_models
