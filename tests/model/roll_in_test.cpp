// Roll-in: the bank follows the flight's at most at the roll rate.
#include "gyropanel/model/instrument_models/roll_in.hpp"

#include <gtest/gtest.h>

namespace gyropanel::instrument_models {
namespace {

TEST(RollIn, RollsTowardTheTargetBankAtTheRollRate) {
  RealInstrumentParams p;
  p.roll_rate_dps = 15.0;
  RollInState s;
  for (int i = 0; i < 20; ++i) roll_in_step(s, p, 30.0, 0.05);  // 1 s
  EXPECT_NEAR(s.bank_deg, 15.0, 1e-12);
  EXPECT_NEAR(s.roll_rate_dps, 15.0, 1e-9);
}

TEST(RollIn, StopsAtTheTargetAndItsRateFallsToZero) {
  const RealInstrumentParams p;
  RollInState s;
  for (int i = 0; i < 60; ++i) roll_in_step(s, p, -20.0, 0.05);  // 3 s: reached after 1.33 s
  EXPECT_EQ(s.bank_deg, -20.0);
  EXPECT_EQ(s.roll_rate_dps, 0.0);
}

TEST(RollIn, FollowsASmallChangeWithinOneStep) {
  const RealInstrumentParams p;
  RollInState s{10.0, 0.0};
  roll_in_step(s, p, 10.5, 0.05);  // 0.5 deg < 15 deg/s x 0.05 s
  EXPECT_EQ(s.bank_deg, 10.5);
  EXPECT_NEAR(s.roll_rate_dps, 10.0, 1e-9);
}

TEST(RollIn, AZeroLengthStepKeepsTheBankAndTheLastRate) {
  const RealInstrumentParams p;
  RollInState s{5.0, 12.0};
  roll_in_step(s, p, 30.0, 0.0);
  EXPECT_EQ(s.bank_deg, 5.0);
  EXPECT_EQ(s.roll_rate_dps, 12.0);
}

}  // namespace
}  // namespace gyropanel::instrument_models
