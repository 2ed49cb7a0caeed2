// The fly mode's session: the keys' steps, the fixed model step whatever the frame rate, and
// the schedule it keeps flying the same path again headless, bit for bit.
#include "gyropanel/session/fly_session.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "gyropanel/model/table_reader.hpp"

namespace gyropanel::session {
namespace {

PointMassState level_start() {
  return point_mass_trim(point_mass_aircraft(default_aircraft_profile()), Vec3{0, 0, 1000}, 55.0, 0.0, 0.0);
}

TEST(FlySession, KeysMoveTheControlsInFlightGearsStepsWithinTheirRanges) {
  FlySession s(default_aircraft_profile(), {}, level_start(), 0.0, 0.5);
  for (int i = 0; i < 25; ++i) s.press(FlyKey::AileronRight);
  EXPECT_EQ(s.controls().aileron, 1.0);  // twenty presses are full deflection; more stay there
  s.press(FlyKey::AileronLeft);
  EXPECT_DOUBLE_EQ(s.controls().aileron, 0.95);
  s.press(FlyKey::ElevatorDown);  // the up arrow: stick forward, nose down
  EXPECT_DOUBLE_EQ(s.controls().elevator, 0.05);
  s.press(FlyKey::ElevatorUp);
  s.press(FlyKey::ElevatorUp);
  EXPECT_DOUBLE_EQ(s.controls().elevator, -0.05);
  s.press(FlyKey::ThrottleUp);
  EXPECT_DOUBLE_EQ(s.controls().throttle, 0.51);
  for (int i = 0; i < 80; ++i) s.press(FlyKey::ThrottleDown);
  EXPECT_EQ(s.controls().throttle, 0.0);
  s.press(FlyKey::Centre);
  EXPECT_EQ(s.controls().aileron, 0.0);
  EXPECT_EQ(s.controls().elevator, 0.0);
  EXPECT_EQ(s.controls().throttle, 0.0);  // the throttle stays where it is
}

// Frames of uneven lengths, keys between them: the same path as the schedule flown headless.
TEST(FlySession, TheScheduleItKeepsFliesTheSamePathHeadless) {
  FlySession s(default_aircraft_profile(), {}, level_start(), 0.0, 0.7);
  const double frames[] = {0.016, 0.017, 0.033, 0.0167, 0.05, 0.3};
  for (int i = 0; i < 3000; ++i) {
    if (i == 100) s.press(FlyKey::AileronRight);
    if (i == 140) s.press(FlyKey::AileronLeft);
    if (i == 900) s.press(FlyKey::ElevatorUp);
    if (i == 930) s.press(FlyKey::Centre);
    if (i == 1500) s.press(FlyKey::ThrottleUp);
    s.advance(frames[i % 6]);
  }
  s.stop();
  ASSERT_TRUE(s.stopped());
  const FlownPath again =
      fly_schedule(point_mass_aircraft(default_aircraft_profile()), level_start(), s.schedule(), 0.0);
  ASSERT_EQ(again.samples.size(), s.flown().samples.size());
  for (std::size_t i = 0; i < again.samples.size(); ++i) {
    ASSERT_EQ(again.samples[i].t_s, s.flown().samples[i].t_s) << i;
    ASSERT_EQ(again.samples[i].position_m, s.flown().samples[i].position_m) << i;
    ASSERT_EQ(again.samples[i].bank_rad, s.flown().samples[i].bank_rad) << i;
  }
  EXPECT_NE(s.state().bank_rad, 0.0);
  EXPECT_NEAR(s.readings().t_s, s.flight_time_s(), 0.05);  // the instruments keep up
  EXPECT_NEAR(s.readings().bank_deg, s.state().bank_rad * 180.0 / 3.14159265358979323846, 0.5);
  EXPECT_GT(s.state().position_m.z, 1000.0);  // it climbed after the elevator went back
}

TEST(FlySession, ALongFrameIsFlownAsAQuarterSecond) {
  FlySession s(default_aircraft_profile(), {}, level_start(), 0.0, 0.7);
  s.advance(5.0);
  EXPECT_NEAR(s.flight_time_s(), kMaxFlyFrameS, 1e-9);
  s.stop();
  EXPECT_EQ(s.schedule().rows.size(), 2u);
  EXPECT_EQ(s.flown().samples.size(), 4u);  // 0, 0.1, 0.2 and the end at 0.25
}

TEST(FlySession, FromAReplayStartsWhereTheReplayIs) {
  TableReadResult table = read_table_file(std::string(GYROPANEL_SOURCE_DIR) + "/flights/flight1.csv");
  ASSERT_TRUE(table.plan);
  const Trajectory t(*table.plan, default_aircraft_profile(), SimOptions{});
  const FlySession s = fly_from_replay(t, table.plan->settings, 360.0);
  const FlightState f = t.state_at(360.0);
  EXPECT_EQ(s.state().position_m, f.position);
  EXPECT_DOUBLE_EQ(s.state().tas_mps, f.tas_mps);
  EXPECT_NEAR(s.state().bank_rad * 180.0 / 3.14159265358979323846, f.roll_deg, 1e-9);
  EXPECT_EQ(s.start_offset_s(), 360.0);
  EXPECT_GT(s.controls().throttle, 0.0);
}

// Taken over from a replay with its real instruments, the fly mode's instruments carry on from
// theirs (the fuel burnt in 20 minutes, the heading indicator's drift) instead of starting
// settled with full tanks.
TEST(FlySession, FromAReplayTheInstrumentsCarryOnFromTheReplays) {
  TableReadResult table = read_table_file(std::string(GYROPANEL_SOURCE_DIR) + "/flights/flight1.csv");
  ASSERT_TRUE(table.plan);
  const auto t = std::make_shared<const Trajectory>(*table.plan, default_aircraft_profile(), SimOptions{});
  const RealInstruments replay(t, table.plan->settings.environment);
  const double at_s = 1200.0;
  const RealReadings then = replay.evaluate_at(at_s);
  const FlySession carried = fly_from_replay(*t, table.plan->settings, at_s, &replay);
  const FlySession fresh = fly_from_replay(*t, table.plan->settings, at_s);
  EXPECT_EQ(carried.start_offset_s(), at_s);                        // on one of the instruments' steps
  EXPECT_LT(then.fuel_ind_kg, fresh.readings().fuel_ind_kg - 1.0);  // the fresh start has full tanks
  EXPECT_NEAR(carried.readings().fuel_ind_kg, then.fuel_ind_kg, 1e-9);
  EXPECT_NEAR(carried.readings().heading_ind_deg, then.heading_ind_deg, 0.5);
  EXPECT_EQ(carried.readings().kollsman_hpa, then.kollsman_hpa);
}

}  // namespace
}  // namespace gyropanel::session
