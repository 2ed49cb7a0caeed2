// The inclinometer's ball, on the specific force of coordinated and uncoordinated flight.
#include "gyropanel/model/instrument_models/slip_ball.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/test_constants.hpp"

namespace gyropanel::instrument_models {
namespace {

using test::kG, test::kPi;

Frames with_force(double lateral_mps2, double normal_mps2) {
  Frames f;
  f.f_body_mps2 = {0.0, lateral_mps2, -normal_mps2};
  return f;
}

TEST(SlipBall, IsCentredInACoordinatedTurn) {
  const double v = 55.0, omega = 3.0 * kPi / 180.0;
  const double bank_deg = std::atan(v * omega / kG) * 180.0 / kPi;
  const Frames turn = frames_of({.bank_deg = bank_deg, .v_hor_mps = v, .turn_rate_dps = 3.0});
  const RealInstrumentParams p;
  EXPECT_NEAR(ball_target(turn, p.ball_full_scale_ratio), 0.0, 1e-12);
  SlipBallState s = slip_ball_start(turn, p);
  for (int i = 0; i < 200; ++i) slip_ball_step(s, p, turn, 0.05);
  EXPECT_NEAR(slip_ball_read(s), 0.0, 1e-12);
}

TEST(SlipBall, GoesToTheOutsideOfASkiddingTurnAndIsPinnedAtTheStop) {
  // A flat right turn: the floor pushes right, the ball rolls left (outside), to the stop.
  const Frames flat = frames_of({.v_hor_mps = 55.0, .turn_rate_dps = 3.0});
  const RealInstrumentParams p;
  EXPECT_EQ(ball_target(flat, p.ball_full_scale_ratio), -1.0);  // ratio 0.29 > full scale 0.15
  EXPECT_EQ(ball_target(with_force(-0.5 * kG, kG), p.ball_full_scale_ratio), 1.0);
}

TEST(SlipBall, DeflectsInProportionToTheLateralOverNormalForceBelowTheStop) {
  EXPECT_NEAR(ball_target(with_force(0.075 * kG, kG), 0.15), -0.5, 1e-12);
  EXPECT_NEAR(ball_target(with_force(-0.03 * 2.0 * kG, 2.0 * kG), 0.15), 0.2, 1e-12);
}

TEST(SlipBall, WithoutNormalForceGoesToTheStopThePushSends) {
  EXPECT_EQ(ball_target(with_force(1.0, 0.0), 0.15), -1.0);
  EXPECT_EQ(ball_target(with_force(-1.0, -2.0), 0.15), 1.0);
  EXPECT_EQ(ball_target(with_force(0.0, 0.0), 0.15), 0.0);
}

TEST(SlipBall, LagsByItsTimeConstant) {
  RealInstrumentParams p;
  p.ball_lag_s = 1.0;
  SlipBallState s;
  const Frames skid = with_force(0.075 * kG, kG);  // target -0.5
  for (int i = 0; i < 20; ++i) slip_ball_step(s, p, skid, 0.05);
  EXPECT_NEAR(slip_ball_read(s), -0.5 * (1.0 - std::exp(-1.0)), 1e-12);
}

}  // namespace
}  // namespace gyropanel::instrument_models
