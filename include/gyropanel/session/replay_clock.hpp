#pragma once
// Replay time, paced against the wall clock: play, pause, speed (0.1x ... 64x, or as fast as
// frames can be drawn), seek, step one sample, loop. No SDL, no ImGui: unit-tested alone.
#include <algorithm>
#include <array>
#include <optional>
#include <vector>

namespace gyropanel::session {

class ReplayClock {
 public:
  static constexpr std::array<double, 11> kSpeeds{0.1, 0.25, 0.5, 1, 2, 4, 8, 16, 32, 64, 0};
  static constexpr double kMinSpeed = 0.1, kMaxSpeed = 64.0;
  // In "as fast as possible" mode each frame moves this many samples, whatever the wall time.
  static constexpr int kMaxModeSamplesPerFrame = 200;
  // A wall-clock gap longer than this (a stall, a dragged window) counts as this much.
  static constexpr double kMaxWallStep_s = 0.25;

  ReplayClock() = default;
  // A new flight: duration and the sample times of its grid (ascending, first 0, last = end).
  void reset(double duration_s, std::vector<double> sample_times);

  double time() const { return t_s_; }
  double duration() const { return duration_s_; }
  bool playing() const { return playing_; }
  double speed() const { return speed_; }
  bool as_fast_as_possible() const { return max_mode_; }
  bool loop() const { return loop_; }
  bool at_end() const { return t_s_ >= duration_s_; }

  void play();  // from the end (without loop) it starts again at 0
  void pause() { playing_ = false; }
  void toggle() { playing_ ? pause() : play(); }
  void set_loop(bool on) { loop_ = on; }
  void set_speed(double speed);  // clamped to [0.1, 64]; leaves fast mode
  void set_as_fast_as_possible(bool on) { max_mode_ = on; }
  void faster();  // next speed in kSpeeds; after 64x comes fast mode
  void slower();

  // A time the replay cannot pass (a lesson's unanswered question): seek, step and advance stop
  // there, and playing pauses on reaching it. Going back is allowed. nullopt: no limit.
  void set_limit(std::optional<double> t_s);
  std::optional<double> limit() const { return limit_s_; }
  bool at_limit() const { return limit_s_ && t_s_ >= *limit_s_; }

  void seek(double t_s);  // clamped to [0, duration] (and to the limit)
  void seek_relative(double dt_s) { seek(t_s_ + dt_s); }
  // To the n-th next (n > 0) or previous (n < 0) sample of the grid. Pauses.
  void step(int n);

  // Moves time on by dt_wall seconds of wall clock; returns the new time.
  double advance(double dt_wall_s);

 private:
  double t_s_ = 0.0, duration_s_ = 0.0, speed_ = 1.0;
  bool playing_ = false, loop_ = false, max_mode_ = false;
  std::vector<double> grid_;
  std::optional<double> limit_s_;

  double end_s() const { return limit_s_ ? std::min(*limit_s_, duration_s_) : duration_s_; }
};

// "1x", "0.25x", "64x", "max".
const char* speed_label(double speed, bool max_mode);

}  // namespace gyropanel::session
