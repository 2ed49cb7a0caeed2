// Instrument readings at hand-computed states.
#include "gyropanel/model/instruments.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "gyropanel/model/atmosphere.hpp"
#include "gyropanel/model/units.hpp"
#include "support/test_constants.hpp"

namespace gyropanel {
namespace {

using test::kG;

// ---- wrap_360 and the compass ----

TEST(InstrumentsTest, Wrap360FoldsAnyAngleIntoZeroTo360) {
  EXPECT_DOUBLE_EQ(wrap_360(0.0), 0.0);
  EXPECT_DOUBLE_EQ(wrap_360(-90.0), 270.0);
  EXPECT_DOUBLE_EQ(wrap_360(720.0), 0.0);
  EXPECT_DOUBLE_EQ(wrap_360(-360.0), 0.0);
  EXPECT_DOUBLE_EQ(wrap_360(360.0), 0.0);
  EXPECT_DOUBLE_EQ(wrap_360(-270.0), 90.0);
  EXPECT_DOUBLE_EQ(wrap_360(359.5), 359.5);
  EXPECT_DOUBLE_EQ(wrap_360(-725.0), 355.0);
  EXPECT_FALSE(std::signbit(wrap_360(-0.0)));
  EXPECT_FALSE(std::signbit(wrap_360(-720.0)));
}

TEST(InstrumentsTest, Wrap360NeverReturns360) {
  // -1e-17 + 360 rounds to exactly 360 in double; the result must still be in [0, 360).
  for (double d : {-1e-17, -1e-14, -5e-324, 360.0 * 1e6 - 1e-9, -360.0 * 1e6 - 1e-12, 1e300, -1e300}) {
    const double w = wrap_360(d);
    EXPECT_GE(w, 0.0) << d;
    EXPECT_LT(w, 360.0) << d;
  }
}

TEST(InstrumentsTest, Wrap360IsSymmetricForNegatives) {
  for (double d = 0.0; d < 1000.0; d += 7.25) {
    const double sum = wrap_360(d) + wrap_360(-d);
    EXPECT_TRUE(std::abs(sum - 360.0) < 1e-9 || std::abs(sum) < 1e-9) << d;
  }
}

TEST(InstrumentsTest, CompassNeedleOppositeTheNose) {
  const CompassReading north = read_compass(0.0);
  EXPECT_DOUBLE_EQ(north.heading_deg, 0.0);
  EXPECT_DOUBLE_EQ(north.sketch_angle_deg, 0.0);
  EXPECT_DOUBLE_EQ(north.needle_deg, 180.0);

  // The seed's flight 1 flies heading -270, which is east (90).
  const CompassReading east = read_compass(-270.0);
  EXPECT_DOUBLE_EQ(east.heading_deg, 90.0);
  EXPECT_DOUBLE_EQ(east.sketch_angle_deg, 90.0);
  EXPECT_DOUBLE_EQ(east.needle_deg, 270.0);

  const CompassReading sw = read_compass(-135.0);
  EXPECT_DOUBLE_EQ(sw.heading_deg, 225.0);
  EXPECT_DOUBLE_EQ(sw.needle_deg, 45.0);

  const CompassReading full = read_compass(540.0);
  EXPECT_DOUBLE_EQ(full.heading_deg, 180.0);
  EXPECT_DOUBLE_EQ(full.needle_deg, 0.0);
}

// ---- attitude indicator ----

TEST(InstrumentsTest, HorizonLevelFlightIsTheDiameter) {
  const HorizonLine h = horizon_endpoints(0.0, 0.0, 100.0);
  EXPECT_NEAR(h.x1, 100.0, 1e-12);
  EXPECT_NEAR(h.y1, 0.0, 1e-12);
  EXPECT_NEAR(h.x2, -100.0, 1e-12);
  EXPECT_NEAR(h.y2, 0.0, 1e-12);
}

TEST(InstrumentsTest, HorizonNoseUpMovesDownAndShortens) {
  const HorizonLine h = horizon_endpoints(0.0, 30.0, 100.0);
  EXPECT_NEAR(h.y1, -50.0, 1e-12);  // r sin 30 below the centre
  EXPECT_NEAR(h.y2, -50.0, 1e-12);
  EXPECT_NEAR(h.x1, 100.0 * std::sqrt(3.0) / 2.0, 1e-12);  // r cos 30
  EXPECT_NEAR(h.x2, -100.0 * std::sqrt(3.0) / 2.0, 1e-12);
  // Both ends on the rim.
  EXPECT_NEAR(std::hypot(h.x1, h.y1), 100.0, 1e-12);

  const HorizonLine down = horizon_endpoints(0.0, -30.0, 100.0);
  EXPECT_NEAR(down.y1, 50.0, 1e-12);  // nose down: horizon above the centre
}

TEST(InstrumentsTest, HorizonVerticalClimbDegeneratesAtBottomEdge) {
  const HorizonLine h = horizon_endpoints(0.0, 90.0, 100.0);
  EXPECT_NEAR(h.x1, 0.0, 1e-12);
  EXPECT_NEAR(h.x2, 0.0, 1e-12);
  EXPECT_NEAR(h.y1, -100.0, 1e-12);
  EXPECT_NEAR(h.y2, -100.0, 1e-12);
  // Beyond 90 the pitch is clamped: still the bottom edge.
  const HorizonLine beyond = horizon_endpoints(0.0, 120.0, 100.0);
  EXPECT_NEAR(beyond.y1, -100.0, 1e-12);
}

TEST(InstrumentsTest, HorizonRightBankRaisesRightEnd) {
  const HorizonLine h = horizon_endpoints(30.0, 0.0, 100.0);
  EXPECT_NEAR(h.x1, 100.0 * std::sqrt(3.0) / 2.0, 1e-12);
  EXPECT_NEAR(h.y1, 50.0, 1e-12);  // right end up
  EXPECT_NEAR(h.x2, -100.0 * std::sqrt(3.0) / 2.0, 1e-12);
  EXPECT_NEAR(h.y2, -50.0, 1e-12);
  EXPECT_GT(h.y1, h.y2);

  const HorizonLine left = horizon_endpoints(-30.0, 0.0, 100.0);
  EXPECT_LT(left.y1, left.y2);  // left bank: right end down
}

TEST(InstrumentsTest, HorizonBankedAndPitchedKeepsEndsOnRim) {
  const HorizonLine h = horizon_endpoints(25.0, 10.0, 80.0);
  EXPECT_NEAR(std::hypot(h.x1, h.y1), 80.0, 1e-12);
  EXPECT_NEAR(std::hypot(h.x2, h.y2), 80.0, 1e-12);
  // The chord's distance from the centre stays r sin(pitch) whatever the roll.
  const double mid_x = (h.x1 + h.x2) / 2.0, mid_y = (h.y1 + h.y2) / 2.0;
  EXPECT_NEAR(std::hypot(mid_x, mid_y), 80.0 * std::sin(units::deg_to_rad(10.0)), 1e-12);
}

TEST(InstrumentsTest, HorizonRollMirrorSymmetry) {
  // Rolling the other way mirrors the picture about the vertical axis.
  for (double roll : {10.0, 45.0, 100.0, 200.0}) {
    for (double pitch : {-40.0, 0.0, 15.0}) {
      const HorizonLine a = horizon_endpoints(roll, pitch, 50.0);
      const HorizonLine b = horizon_endpoints(-roll, pitch, 50.0);
      EXPECT_NEAR(a.x1, -b.x2, 1e-12);
      EXPECT_NEAR(a.y1, b.y2, 1e-12);
      EXPECT_NEAR(a.x2, -b.x1, 1e-12);
      EXPECT_NEAR(a.y2, b.y1, 1e-12);
    }
  }
}

TEST(InstrumentsTest, HorizonFullRollIsIdentity) {
  const HorizonLine a = horizon_endpoints(20.0, 5.0, 50.0);
  const HorizonLine b = horizon_endpoints(380.0, 5.0, 50.0);
  EXPECT_NEAR(a.x1, b.x1, 1e-9);
  EXPECT_NEAR(a.y1, b.y1, 1e-9);
}

// ---- turn and slip ----

TEST(InstrumentsTest, TurnNeedleAtStandardRate) {
  const TurnSlipReading right = read_turn_slip(3.0, 0.0, kG);
  EXPECT_DOUBLE_EQ(right.turn_rate_std, 1.0);
  EXPECT_DOUBLE_EQ(right.needle_deg, kStandardRateNeedleDeg);
  const TurnSlipReading left = read_turn_slip(-3.0, 0.0, kG);
  EXPECT_DOUBLE_EQ(left.needle_deg, -kStandardRateNeedleDeg);
  const TurnSlipReading straight = read_turn_slip(0.0, 0.0, kG);
  EXPECT_DOUBLE_EQ(straight.needle_deg, 0.0);
  EXPECT_DOUBLE_EQ(straight.ball, 0.0);
  EXPECT_FALSE(std::signbit(straight.ball));  // prints as 0, not -0
}

TEST(InstrumentsTest, TurnNeedleStopsAtTwoAndAHalfStandardRate) {
  const TurnSlipReading fast = read_turn_slip(12.0, 0.0, kG);
  EXPECT_DOUBLE_EQ(fast.turn_rate_std, 4.0);  // the number is not clamped
  EXPECT_DOUBLE_EQ(fast.needle_deg, kTurnNeedleMaxStdRate * kStandardRateNeedleDeg);
  EXPECT_DOUBLE_EQ(read_turn_slip(-12.0, 0.0, kG).needle_deg, -kTurnNeedleMaxStdRate * kStandardRateNeedleDeg);
}

struct TurnForces {
  double lateral, normal;
};
// Body-axis specific force of a level turn at speed v and rate w with bank phi.
TurnForces turn_forces(double v_mps, double rate_dps, double bank_deg) {
  const double w = units::deg_to_rad(rate_dps), phi = units::deg_to_rad(bank_deg);
  return {v_mps * w * std::cos(phi) - kG * std::sin(phi), v_mps * w * std::sin(phi) + kG * std::cos(phi)};
}

TEST(InstrumentsTest, BallCentredInCoordinatedTurn) {
  const double v = units::kt_to_mps(100.0);
  const double bank = units::rad_to_deg(std::atan(v * units::deg_to_rad(3.0) / kG));
  EXPECT_NEAR(bank, 15.4, 0.1);  // reference-facts: 100 kt at 3 deg/s -> 15.4 deg
  const TurnForces f = turn_forces(v, 3.0, bank);
  const TurnSlipReading r = read_turn_slip(3.0, f.lateral, f.normal);
  EXPECT_NEAR(r.ball, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.needle_deg, kStandardRateNeedleDeg);
}

TEST(InstrumentsTest, BallInsideTheTurnWhenSlipping) {
  // Right turn with too much bank: lateral force to the left, ball to the right (inside).
  const double v = units::kt_to_mps(100.0);
  const TurnForces slip = turn_forces(v, 3.0, 25.0);
  EXPECT_LT(slip.lateral, 0.0);
  EXPECT_GT(read_turn_slip(3.0, slip.lateral, slip.normal).ball, 0.0);
  // Left turn, too much left bank: ball to the left.
  const TurnForces lslip = turn_forces(v, -3.0, -25.0);
  EXPECT_LT(read_turn_slip(-3.0, lslip.lateral, lslip.normal).ball, 0.0);
}

TEST(InstrumentsTest, BallOutsideTheTurnWhenSkidding) {
  // Right turn with too little bank: ball to the left (outside).
  const double v = units::kt_to_mps(100.0);
  const TurnForces skid = turn_forces(v, 3.0, 5.0);
  EXPECT_GT(skid.lateral, 0.0);
  EXPECT_LT(read_turn_slip(3.0, skid.lateral, skid.normal).ball, 0.0);
  // A flat turn (no bank at all) skids too.
  const TurnForces flat = turn_forces(v, 3.0, 0.0);
  EXPECT_LT(read_turn_slip(3.0, flat.lateral, flat.normal).ball, 0.0);
}

TEST(InstrumentsTest, BallStopAtFifteenPercentLateral) {
  EXPECT_NEAR(read_turn_slip(0.0, -0.15 * kG, kG).ball, 1.0, 1e-12);
  EXPECT_NEAR(read_turn_slip(0.0, 0.15 * kG, kG).ball, -1.0, 1e-12);
  EXPECT_NEAR(read_turn_slip(0.0, -0.075 * kG, kG).ball, 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(read_turn_slip(0.0, -0.5 * kG, kG).ball, 1.0);
  EXPECT_DOUBLE_EQ(read_turn_slip(0.0, 0.5 * kG, kG).ball, -1.0);
}

TEST(InstrumentsTest, BallWithoutFloorLoadRunsToTheStop) {
  EXPECT_DOUBLE_EQ(read_turn_slip(0.0, -1.0, 0.0).ball, 1.0);
  EXPECT_DOUBLE_EQ(read_turn_slip(0.0, 1.0, 0.0).ball, -1.0);
  EXPECT_DOUBLE_EQ(read_turn_slip(0.0, -1.0, -kG).ball, 1.0);  // inverted
  EXPECT_DOUBLE_EQ(read_turn_slip(0.0, 1.0, -kG).ball, -1.0);
  EXPECT_DOUBLE_EQ(read_turn_slip(0.0, 0.0, 0.0).ball, 0.0);
}

// ---- altimeter ----

TEST(InstrumentsTest, AltimeterHandsAllPointUpAtZeroFeet) {
  const AltimeterReading a = read_altimeter(0.0);
  EXPECT_DOUBLE_EQ(a.altitude_ft, 0.0);
  EXPECT_DOUBLE_EQ(a.hundreds_deg, 0.0);
  EXPECT_DOUBLE_EQ(a.thousands_deg, 0.0);
  EXPECT_DOUBLE_EQ(a.ten_thousands_deg, 0.0);
}

TEST(InstrumentsTest, AltimeterHandsAt1500FeetAreHalfAndFifteenHundredthsOfATurn) {
  const AltimeterReading a = read_altimeter(units::ft_to_m(1500.0));
  EXPECT_NEAR(a.altitude_ft, 1500.0, 1e-9);
  EXPECT_NEAR(a.hundreds_deg, 180.0, 1e-9);  // 500 ft past the thousand: half a turn
  EXPECT_NEAR(a.thousands_deg, 54.0, 1e-9);  // 1.5 of 10: 0.15 turn
  EXPECT_NEAR(a.ten_thousands_deg, 5.4, 1e-9);
}

TEST(InstrumentsTest, AltimeterHandsAt12345FeetEachTurnByTheirOwnScale) {
  const AltimeterReading a = read_altimeter(units::ft_to_m(12345.0));
  EXPECT_NEAR(a.altitude_ft, 12345.0, 1e-9);
  EXPECT_NEAR(a.hundreds_deg, 124.2, 1e-9);   // 0.345 turn
  EXPECT_NEAR(a.thousands_deg, 84.42, 1e-9);  // 1.2345 turns -> 0.2345 turn
  EXPECT_NEAR(a.ten_thousands_deg, 44.442, 1e-9);
}

TEST(InstrumentsTest, AltimeterBelowSeaLevelWraps) {
  const AltimeterReading a = read_altimeter(units::ft_to_m(-100.0));
  EXPECT_NEAR(a.hundreds_deg, 324.0, 1e-9);
  EXPECT_NEAR(a.thousands_deg, 356.4, 1e-9);
}

// ---- the whole panel ----

FlightState sample_state() {
  FlightState s;
  s.t_s = 125.0;
  s.maneuver = 2;
  s.position = {1000.0, -200.0, 1524.0};  // 5000 ft
  s.v_hor_mps = 50.0;
  s.v_vert_mps = 5.08;  // 1000 fpm
  s.tas_mps = 51.4444;  // 100 kt
  s.heading_deg = -45.0;
  s.turn_rate_dps = 1.5;
  s.pitch_deg = 5.0;
  s.roll_deg = -12.0;
  s.lateral_accel_mps2 = -0.1 * kG;
  s.normal_accel_mps2 = kG;
  s.rpm = 2300.0;
  s.tank_count = 3;
  s.fuel_kg = {40.0, 30.0, -0.5, 0.0};
  s.air = isa_at(1524.0);
  s.mach = s.tas_mps / s.air.speed_of_sound_mps;
  return s;
}

AircraftProfile three_tank_profile() {
  AircraftProfile p;
  p.tanks = {{"left", 55.0, 50.0}, {"centre", 40.0, 40.0}, {"right", 55.0, 50.0}};
  return p;
}

TEST(InstrumentsTest, ReadInstrumentsFillsEveryDial) {
  const FlightState s = sample_state();
  const Readings r = read_instruments(s, three_tank_profile());
  EXPECT_DOUBLE_EQ(r.t_s, 125.0);
  EXPECT_EQ(r.maneuver, 2);
  EXPECT_NEAR(r.airspeed_kt, 100.0, 1e-3);
  EXPECT_NEAR(r.airspeed_kmh, 185.2, 1e-3);
  EXPECT_NEAR(r.vsi_fpm, 1000.0, 1e-9);
  EXPECT_DOUBLE_EQ(r.vertical_speed_mps, 5.08);
  EXPECT_NEAR(r.altimeter.altitude_ft, 5000.0, 1e-9);
  EXPECT_DOUBLE_EQ(r.altitude_m, 1524.0);
  EXPECT_DOUBLE_EQ(r.compass.heading_deg, 315.0);
  EXPECT_DOUBLE_EQ(r.compass.needle_deg, 135.0);
  EXPECT_DOUBLE_EQ(r.attitude.roll_deg, -12.0);
  EXPECT_DOUBLE_EQ(r.attitude.pitch_deg, 5.0);
  EXPECT_DOUBLE_EQ(r.turn_slip.turn_rate_std, 0.5);
  EXPECT_DOUBLE_EQ(r.turn_slip.needle_deg, 0.5 * kStandardRateNeedleDeg);
  EXPECT_NEAR(r.turn_slip.ball, 0.1 / 0.15, 1e-12);
  EXPECT_DOUBLE_EQ(r.rpm, 2300.0);
  EXPECT_DOUBLE_EQ(r.mach, s.mach);
  // ISA at 1524 m: 278.244 K = 5.094 C; pressure 843.1 hPa.
  EXPECT_NEAR(r.oat_c, 5.094, 1e-3);
  EXPECT_NEAR(r.pressure_hpa, 843.1, 0.1);
  EXPECT_EQ(r.tank_count, 3);
  EXPECT_DOUBLE_EQ(r.fuel_kg[0], 40.0);
  EXPECT_DOUBLE_EQ(r.fuel_kg[1], 30.0);
  EXPECT_DOUBLE_EQ(r.fuel_kg[2], 0.0);  // an empty tank reads empty, not negative
  EXPECT_DOUBLE_EQ(r.fuel_kg[3], 0.0);
  EXPECT_DOUBLE_EQ(r.fuel_capacity_kg[0], 55.0);
  EXPECT_DOUBLE_EQ(r.fuel_capacity_kg[1], 40.0);
  EXPECT_DOUBLE_EQ(r.fuel_capacity_kg[2], 55.0);
  EXPECT_DOUBLE_EQ(r.fuel_capacity_kg[3], 0.0);
}

TEST(InstrumentsTest, ReadInstrumentsClampsPitchForTheDial) {
  FlightState s = sample_state();
  s.pitch_deg = 95.0;
  EXPECT_DOUBLE_EQ(read_instruments(s, three_tank_profile()).attitude.pitch_deg, 90.0);
  s.pitch_deg = -95.0;
  EXPECT_DOUBLE_EQ(read_instruments(s, three_tank_profile()).attitude.pitch_deg, -90.0);
}

TEST(InstrumentsTest, ReadInstrumentsOnTheGround) {
  FlightState s;
  s.air = isa_at(0.0);
  s.tank_count = 3;
  s.fuel_kg = {55.0, 40.0, 55.0, 0.0};
  const Readings r = read_instruments(s, three_tank_profile());
  EXPECT_DOUBLE_EQ(r.airspeed_kt, 0.0);
  EXPECT_DOUBLE_EQ(r.vsi_fpm, 0.0);
  EXPECT_DOUBLE_EQ(r.altimeter.hundreds_deg, 0.0);
  EXPECT_NEAR(r.oat_c, 15.0, 1e-12);
  EXPECT_NEAR(r.pressure_hpa, 1013.25, 1e-9);
  EXPECT_DOUBLE_EQ(r.turn_slip.ball, 0.0);
  EXPECT_DOUBLE_EQ(r.fuel_kg[1], 40.0);
}

}  // namespace
}  // namespace gyropanel
