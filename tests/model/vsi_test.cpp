// The VSI: a steady climb read through the case's first-order lag.
#include "gyropanel/model/instrument_models/vsi.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gyropanel::instrument_models {
namespace {

constexpr double kFpm = 0.3048 / 60.0;  // m/s per ft/min

// The reading `seconds` into a steady climb at `climb_fpm` begun from level flight.
double reading_after(double seconds, double climb_fpm, const RealInstrumentParams& p, double dt_s = 0.05) {
  const double vz = climb_fpm * kFpm;
  VsiState s = vsi_start(1000.0);
  const int n = int(std::lround(seconds / dt_s));
  for (int i = 1; i <= n; ++i) vsi_step(s, p, 1000.0 + vz * i * dt_s, dt_s);
  return vsi_read_fpm(s, p, 1000.0 + vz * n * dt_s);
}

TEST(Vsi, ReadsZeroInLevelFlight) {
  const RealInstrumentParams p;
  EXPECT_EQ(reading_after(30.0, 0.0, p), 0.0);
}

TEST(Vsi, ReadsASteadyClimbAfterAFirstOrderRiseOf63PercentAtItsLag) {
  RealInstrumentParams p;
  p.vsi_lag_s = 6.0;
  EXPECT_NEAR(reading_after(6.0, 1000.0, p), 1000.0 * (1.0 - std::exp(-1.0)), 1e-6);
  EXPECT_NEAR(reading_after(12.0, 1000.0, p), 1000.0 * (1.0 - std::exp(-2.0)), 1e-6);
}

TEST(Vsi, ReadsTheExactClimbRateOnceTheLagHasPassed) {
  const RealInstrumentParams p;
  EXPECT_NEAR(reading_after(300.0, 1000.0, p), 1000.0, 1e-6);
  EXPECT_NEAR(reading_after(300.0, -500.0, p), -500.0, 1e-6);
}

TEST(Vsi, ReadsTheSameWhateverTheStep) {
  const RealInstrumentParams p;
  EXPECT_NEAR(reading_after(6.0, 1000.0, p, 1.0), reading_after(6.0, 1000.0, p, 0.05), 1e-6);
  EXPECT_NEAR(reading_after(6.0, 1000.0, p, 6.0), reading_after(6.0, 1000.0, p, 0.001), 1e-6);
}

TEST(Vsi, WithoutALagReadsTheCaseAtTheStaticPressureAltitude) {
  RealInstrumentParams p;
  p.vsi_lag_s = 0.0;
  VsiState s = vsi_start(0.0);
  vsi_step(s, p, 50.0, 0.05);
  EXPECT_EQ(s.case_alt_m, 50.0);
}

}  // namespace
}  // namespace gyropanel::instrument_models
