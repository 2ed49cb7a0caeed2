// The engine-driven vacuum pump.
#include "gyropanel/model/instrument_models/vacuum.hpp"

#include <gtest/gtest.h>

namespace gyropanel::instrument_models {
namespace {

TEST(Vacuum, GivesFullSuctionFromTheRegulatorsRpmUp) {
  const RealInstrumentParams p;
  EXPECT_EQ(vacuum_suction(p, p.vacuum_full_suction_rpm, false), 1.0);
  EXPECT_EQ(vacuum_suction(p, 2400.0, false), 1.0);
}

TEST(Vacuum, GivesSuctionInProportionBelowIt) {
  RealInstrumentParams p;
  p.vacuum_full_suction_rpm = 700.0;
  EXPECT_DOUBLE_EQ(vacuum_suction(p, 350.0, false), 0.5);
  EXPECT_EQ(vacuum_suction(p, 0.0, false), 0.0);
}

TEST(Vacuum, GivesNothingOnceItFailed) {
  const RealInstrumentParams p;
  EXPECT_EQ(vacuum_suction(p, 2400.0, true), 0.0);
}

}  // namespace
}  // namespace gyropanel::instrument_models
