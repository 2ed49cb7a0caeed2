#include "gyropanel/session/replay_clock.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gyropanel::session {
namespace {

ReplayClock clock_over(double duration, int samples) {
  std::vector<double> grid;
  for (int i = 0; i <= samples; ++i) grid.push_back(duration * i / samples);
  ReplayClock c;
  c.reset(duration, grid);
  return c;
}

TEST(ReplayClock, PausedClockDoesNotMove) {
  auto c = clock_over(100, 100);
  EXPECT_DOUBLE_EQ(c.advance(1.0), 0.0);
}

TEST(ReplayClock, PlaysAtTheChosenSpeedAgainstTheWallClock) {
  auto c = clock_over(100, 100);
  c.play();
  c.advance(0.1);
  EXPECT_NEAR(c.time(), 0.1, 1e-12);
  c.set_speed(8);
  c.advance(0.1);
  EXPECT_NEAR(c.time(), 0.9, 1e-12);
  c.set_speed(1000);  // clamped to 64x
  EXPECT_DOUBLE_EQ(c.speed(), 64.0);
  c.set_speed(0.01);
  EXPECT_DOUBLE_EQ(c.speed(), 0.1);
}

TEST(ReplayClock, LongWallClockGapsAreBounded) {
  auto c = clock_over(100, 100);
  c.play();
  c.advance(5.0);  // e.g. the window was dragged
  EXPECT_NEAR(c.time(), ReplayClock::kMaxWallStep_s, 1e-12);
}

TEST(ReplayClock, StopsAtTheEndOrLoops) {
  auto c = clock_over(10, 10);
  c.play();
  c.set_speed(64);
  for (int i = 0; i < 10; ++i) c.advance(0.1);
  EXPECT_DOUBLE_EQ(c.time(), 10.0);
  EXPECT_FALSE(c.playing());
  c.play();  // from the end: starts again
  EXPECT_DOUBLE_EQ(c.time(), 0.0);
  c.set_loop(true);
  c.seek(9.0);
  c.advance(0.25);  // 16 s of flight at 64x from 9 s: wraps around the end
  EXPECT_TRUE(c.playing());
  EXPECT_LT(c.time(), 10.0);
  EXPECT_NEAR(c.time(), std::fmod(9.0 + 0.25 * 64, 10.0), 1e-9);
}

TEST(ReplayClock, SpeedLadderGoesFromATenthToMax) {
  auto c = clock_over(10, 10);
  c.set_speed(0.1);
  c.slower();
  EXPECT_DOUBLE_EQ(c.speed(), 0.1);
  std::vector<double> seen;
  for (int i = 0; i < 12; ++i) {
    c.faster();
    seen.push_back(c.as_fast_as_possible() ? -1 : c.speed());
  }
  EXPECT_EQ(seen.front(), 0.25);
  EXPECT_EQ(seen[8], 64.0);
  EXPECT_EQ(seen[9], -1);  // after 64x: as fast as possible
  c.slower();
  EXPECT_FALSE(c.as_fast_as_possible());
  EXPECT_DOUBLE_EQ(c.speed(), 64.0);
}

TEST(ReplayClock, FastModeMovesAFixedNumberOfSamplesPerFrame) {
  auto c = clock_over(1000, 10000);  // 0.1 s samples
  c.set_as_fast_as_possible(true);
  c.play();
  c.advance(0.0);
  EXPECT_NEAR(c.time(), ReplayClock::kMaxModeSamplesPerFrame * 0.1, 1e-9);
}

TEST(ReplayClock, StepsOneSampleOfTheGridAndPauses) {
  ReplayClock c;
  c.reset(3.0, {0.0, 0.5, 2.0, 3.0});  // an uneven grid, as maneuvers of different lengths give
  c.play();
  c.step(1);
  EXPECT_FALSE(c.playing());
  EXPECT_DOUBLE_EQ(c.time(), 0.5);
  c.step(1);
  EXPECT_DOUBLE_EQ(c.time(), 2.0);
  c.step(5);
  EXPECT_DOUBLE_EQ(c.time(), 3.0);
  c.step(-1);
  EXPECT_DOUBLE_EQ(c.time(), 2.0);
  c.seek(1.0);  // between samples: back goes to the one before, forward to the one after
  c.step(-1);
  EXPECT_DOUBLE_EQ(c.time(), 0.5);
  c.seek(1.0);
  c.step(1);
  EXPECT_DOUBLE_EQ(c.time(), 2.0);
  c.step(-10);
  EXPECT_DOUBLE_EQ(c.time(), 0.0);
}

TEST(ReplayClock, SeekIsClamped) {
  auto c = clock_over(50, 50);
  c.seek(-3);
  EXPECT_DOUBLE_EQ(c.time(), 0.0);
  c.seek(1e9);
  EXPECT_DOUBLE_EQ(c.time(), 50.0);
  c.seek_relative(-10);
  EXPECT_DOUBLE_EQ(c.time(), 40.0);
}

TEST(ReplayClock, LabelsASpeedAsAFactorOrMax) {
  EXPECT_STREQ(speed_label(0.25, false), "0.25x");
  EXPECT_STREQ(speed_label(64, false), "64x");
  EXPECT_STREQ(speed_label(1, true), "max");
}

}  // namespace
}  // namespace gyropanel::session
