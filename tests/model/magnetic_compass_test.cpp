// The magnetic compass: its target reading under the specific force of the flight (the
// turning and acceleration errors, in both hemispheres) and the card's swing.
#include "gyropanel/model/instrument_models/magnetic_compass.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "support/test_constants.hpp"

namespace gyropanel::instrument_models {
namespace {

using test::kG, test::kPi, test::wrap180;

// A coordinated right turn at the standard rate and 55 m/s, on `heading_deg`.
Frames right_turn(double heading_deg) {
  const double v = 55.0;
  const double bank = std::atan(v * 3.0 * kPi / 180.0 / kG) * 180.0 / kPi;
  return frames_of({.heading_deg = heading_deg, .bank_deg = bank, .v_hor_mps = v, .turn_rate_dps = 3.0});
}

// How far the card is ahead (+) of the heading it should show.
double lead_deg(const Frames& f, double heading_deg, double dip_deg) {
  return wrap180(compass_target_deg(f, 0.0, dip_deg) - heading_deg);
}

TEST(MagneticCompass, ReadsTheMagneticHeadingInStraightAndLevelFlight) {
  for (double dip : {-70.0, 0.0, 66.0})
    for (double heading : {0.0, 90.0, 225.0, 359.0}) {
      const Frames level = frames_of({.heading_deg = heading, .v_hor_mps = 50.0});
      EXPECT_NEAR(lead_deg(level, heading, dip), 0.0, 1e-9) << heading << " dip " << dip;
    }
  const Frames level = frames_of({.heading_deg = 100.0, .v_hor_mps = 50.0});
  EXPECT_NEAR(compass_target_deg(level, 10.0, 60.0), 90.0, 1e-9);  // east variation: reads 10 less
}

TEST(MagneticCompass, TurningFromNorthLagsAndFromSouthLeadsInTheNorthernHemisphere) {
  EXPECT_LT(lead_deg(right_turn(0.0), 0.0, 66.0), -5.0);  // shows a turn the other way at first
  EXPECT_GT(lead_deg(right_turn(180.0), 180.0, 66.0), 5.0);
  EXPECT_NEAR(lead_deg(right_turn(90.0), 90.0, 66.0), 0.0, 2.0);  // east and west: about right
}

TEST(MagneticCompass, TurningErrorIsReversedInTheSouthernHemisphere) {
  EXPECT_GT(lead_deg(right_turn(0.0), 0.0, -66.0), 5.0);
  EXPECT_LT(lead_deg(right_turn(180.0), 180.0, -66.0), -5.0);
  EXPECT_NEAR(lead_deg(right_turn(0.0), 0.0, 66.0), -lead_deg(right_turn(0.0), 0.0, -66.0), 1e-9);
}

TEST(MagneticCompass, HasNoTurningErrorAtTheMagneticEquator) {
  EXPECT_NEAR(lead_deg(right_turn(0.0), 0.0, 0.0), 0.0, 1e-9);
  EXPECT_NEAR(lead_deg(right_turn(180.0), 180.0, 0.0), 0.0, 1e-9);
}

TEST(MagneticCompass, AcceleratingEastOrWestTurnsItNorthAndDeceleratingSouthInTheNorthernHemisphere) {
  const Frames faster_east = frames_of({.heading_deg = 90.0, .v_hor_mps = 50.0, .a_hor_mps2 = 2.0});
  const Frames slower_east = frames_of({.heading_deg = 90.0, .v_hor_mps = 50.0, .a_hor_mps2 = -2.0});
  const Frames faster_west = frames_of({.heading_deg = 270.0, .v_hor_mps = 50.0, .a_hor_mps2 = 2.0});
  EXPECT_LT(lead_deg(faster_east, 90.0, 66.0), -1.0);  // toward north: below 90
  EXPECT_GT(lead_deg(slower_east, 90.0, 66.0), 1.0);
  EXPECT_GT(lead_deg(faster_west, 270.0, 66.0), 1.0);  // toward north: above 270
}

TEST(MagneticCompass, AccelerationErrorIsReversedInTheSouthernHemisphere) {
  const Frames faster_east = frames_of({.heading_deg = 90.0, .v_hor_mps = 50.0, .a_hor_mps2 = 2.0});
  EXPECT_GT(lead_deg(faster_east, 90.0, -66.0), 1.0);  // toward south
  const Frames faster_north = frames_of({.heading_deg = 0.0, .v_hor_mps = 50.0, .a_hor_mps2 = 2.0});
  EXPECT_NEAR(lead_deg(faster_north, 0.0, 66.0), 0.0, 1e-9);  // none on north and south
}

TEST(MagneticCompass, CardOvershootsLikeASecondOrderSystemAndSettles) {
  const RealInstrumentParams p;  // period 8 s, damping 0.3: about 37 % overshoot
  CompassState s = compass_start(0.0);
  double peak = 0.0;
  for (int i = 0; i < 400; ++i) {
    compass_step(s, p, 10.0, 0.05);
    peak = std::max(peak, s.card_deg);
  }
  const double zeta = p.compass_damping;
  const double overshoot = std::exp(-zeta * kPi / std::sqrt(1.0 - zeta * zeta));
  EXPECT_NEAR(peak, 10.0 * (1.0 + overshoot), 0.3);
  for (int i = 0; i < 1200; ++i) compass_step(s, p, 10.0, 0.05);
  EXPECT_NEAR(compass_read_deg(s), 10.0, 1e-3);
}

TEST(MagneticCompass, CardTakesTheShortWayRoundThroughNorth) {
  const RealInstrumentParams p;
  CompassState s = compass_start(350.0);
  compass_step(s, p, 10.0, 0.05);
  EXPECT_GT(s.card_rate_dps, 0.0);
  for (int i = 0; i < 2000; ++i) compass_step(s, p, 10.0, 0.05);
  EXPECT_NEAR(compass_read_deg(s), 10.0, 1e-3);
}

}  // namespace
}  // namespace gyropanel::instrument_models
