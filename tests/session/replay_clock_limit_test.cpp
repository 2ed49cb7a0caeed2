// The replay clock's limit: a lesson's unanswered question the replay cannot pass.
#include <gtest/gtest.h>

#include "gyropanel/session/replay_clock.hpp"

namespace gyropanel::session {
namespace {

ReplayClock evenly_sampled_clock(double duration, int samples) {
  std::vector<double> grid;
  for (int i = 0; i <= samples; ++i) grid.push_back(duration * i / samples);
  ReplayClock c;
  c.reset(duration, grid);
  return c;
}

TEST(ReplayClockLimit, PlayingStopsAndPausesAtTheLimit) {
  auto c = evenly_sampled_clock(100, 100);
  c.set_limit(30.0);
  c.set_speed(64);
  c.play();
  c.advance(0.25);  // 16 s
  EXPECT_NEAR(c.time(), 16.0, 1e-12);
  EXPECT_TRUE(c.playing());
  c.advance(0.25);  // would be 32 s
  EXPECT_DOUBLE_EQ(c.time(), 30.0);
  EXPECT_FALSE(c.playing());
  EXPECT_TRUE(c.at_limit());
  c.play();  // still held there
  c.advance(0.25);
  EXPECT_DOUBLE_EQ(c.time(), 30.0);
}

TEST(ReplayClockLimit, SeekStepAndFastModeStopAtTheLimitButGoBackFreely) {
  auto c = evenly_sampled_clock(100, 10);
  c.set_limit(45.0);
  c.seek(90.0);
  EXPECT_DOUBLE_EQ(c.time(), 45.0);
  c.seek(10.0);
  EXPECT_DOUBLE_EQ(c.time(), 10.0);
  c.step(5);  // 20, 30, 40, 50 -> held at 45
  EXPECT_DOUBLE_EQ(c.time(), 45.0);
  c.step(-1);
  EXPECT_DOUBLE_EQ(c.time(), 40.0);
  c.set_as_fast_as_possible(true);
  c.set_loop(true);  // looping does not jump over the question either
  c.play();
  c.advance(0.0);
  EXPECT_DOUBLE_EQ(c.time(), 45.0);
  EXPECT_FALSE(c.playing());
}

TEST(ReplayClockLimit, ALimitBehindTheReplayPullsItBackAndNoneFreesIt) {
  auto c = evenly_sampled_clock(100, 100);
  c.seek(60.0);
  c.set_limit(20.0);
  EXPECT_DOUBLE_EQ(c.time(), 20.0);
  c.set_limit(std::nullopt);
  c.seek(100.0);
  EXPECT_DOUBLE_EQ(c.time(), 100.0);
  EXPECT_FALSE(c.limit());
}

}  // namespace
}  // namespace gyropanel::session
