// The turn coordinator's needle: rate, roll-rate lead, lag, stop and the electric gyro.
#include "gyropanel/model/instrument_models/turn_coordinator.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gyropanel::instrument_models {
namespace {

void hold_turn_coordinator(TurnCoordinatorState& s, const RealInstrumentParams& p, TurnCoordinatorInputs in,
                           double seconds) {
  in.dt_s = 0.05;
  for (int i = 0; i < int(std::lround(seconds / in.dt_s)); ++i) turn_coordinator_step(s, p, in);
}

TEST(TurnCoordinator, ReadsThreeDegreesPerSecondOnTheStandardRateMarkInAStandardRateTurn) {
  const RealInstrumentParams p;
  TurnCoordinatorState s;
  hold_turn_coordinator(s, p, {.turn_rate_dps = 3.0}, 60.0);
  EXPECT_NEAR(turn_needle_read_dps(s, p), 3.0, 1e-9);
}

TEST(TurnCoordinator, NeedleReaches63PercentOfAStepAfterItsLag) {
  RealInstrumentParams p;
  p.turn_lag_s = 1.5;
  TurnCoordinatorState s;
  hold_turn_coordinator(s, p, {.turn_rate_dps = 3.0}, 1.5);
  EXPECT_NEAR(turn_needle_read_dps(s, p), 3.0 * (1.0 - std::exp(-1.0)), 1e-12);
}

TEST(TurnCoordinator, RollRateMovesTheNeedleBeforeTheTurnStarts) {
  const RealInstrumentParams p;
  TurnCoordinatorState s;
  hold_turn_coordinator(s, p, {.roll_rate_dps = 15.0}, 60.0);
  EXPECT_NEAR(turn_needle_read_dps(s, p), p.turn_roll_rate_gain * 15.0, 1e-9);
}

TEST(TurnCoordinator, NeedleStopsAtTwoAndAHalfStandardRates) {
  const RealInstrumentParams p;
  TurnCoordinatorState s;
  hold_turn_coordinator(s, p, {.turn_rate_dps = -20.0}, 30.0);
  EXPECT_EQ(turn_needle_read_dps(s, p), -p.turn_needle_stop_dps);
  EXPECT_EQ(p.turn_needle_stop_dps, 7.5);
}

TEST(TurnCoordinator, WithoutPowerTheGyroSpinsDownAndTheNeedleFallsWithItsCube) {
  const RealInstrumentParams p;
  TurnCoordinatorState s;
  hold_turn_coordinator(s, p, {.turn_rate_dps = 3.0, .powered = false}, 100.0);
  const double spin = 1.0 - p.gyro_spin_down_per_s * 100.0;  // 0.5
  EXPECT_NEAR(s.spin, spin, 1e-9);
  const double factor = 1.0 - std::pow(1.0 - spin, 3.0);  // 0.875
  // The needle lags the slow fall (0.011 deg/s per s) by about its 1.5 s: a little above.
  EXPECT_NEAR(turn_needle_read_dps(s, p), 3.0 * factor, 0.03);
  EXPECT_GT(turn_needle_read_dps(s, p), 3.0 * factor);
}

}  // namespace
}  // namespace gyropanel::instrument_models
