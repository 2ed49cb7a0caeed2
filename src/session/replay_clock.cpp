#include "gyropanel/session/replay_clock.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace gyropanel::session {

void ReplayClock::reset(double duration_s, std::vector<double> sample_times) {
  duration_s_ = std::max(0.0, duration_s);
  grid_ = std::move(sample_times);
  if (grid_.empty()) grid_ = {0.0, duration_s_};
  t_s_ = 0.0;
}

void ReplayClock::play() {
  if (at_end() && !loop_) t_s_ = 0.0;
  playing_ = true;
}

void ReplayClock::set_speed(double speed) {
  speed_ = std::clamp(speed, kMinSpeed, kMaxSpeed);
  max_mode_ = false;
}

void ReplayClock::faster() {
  if (max_mode_) return;
  for (double s : kSpeeds)
    if (s > speed_ * 1.0001) {
      speed_ = s;
      return;
    }
  max_mode_ = true;  // past 64x
}

void ReplayClock::slower() {
  if (max_mode_) {
    max_mode_ = false;
    speed_ = kMaxSpeed;
    return;
  }
  for (auto it = kSpeeds.rbegin(); it != kSpeeds.rend(); ++it)
    if (*it > 0 && *it < speed_ * 0.9999) {
      speed_ = *it;
      return;
    }
}

void ReplayClock::set_limit(std::optional<double> t_s) {
  limit_s_ = t_s && std::isfinite(*t_s) ? std::optional<double>(std::max(0.0, *t_s)) : std::nullopt;
  if (limit_s_ && t_s_ > *limit_s_) t_s_ = end_s();
}

void ReplayClock::seek(double t_s) {
  if (!std::isfinite(t_s)) return;
  t_s_ = std::clamp(t_s, 0.0, end_s());
}

void ReplayClock::step(int n) {
  playing_ = false;
  if (n == 0 || grid_.empty()) return;
  constexpr double kEps = 1e-9;
  if (n > 0) {
    auto it = std::upper_bound(grid_.begin(), grid_.end(), t_s_ + kEps);
    const auto left = grid_.end() - it;
    it += std::min<std::ptrdiff_t>(n - 1, std::max<std::ptrdiff_t>(0, left - 1));
    t_s_ = it == grid_.end() ? end_s() : std::min(*it, end_s());
  } else {
    auto it = std::lower_bound(grid_.begin(), grid_.end(), t_s_ - kEps);  // first >= t
    const auto before = it - grid_.begin();
    if (before == 0) {
      t_s_ = 0.0;
      return;
    }
    it -= std::min<std::ptrdiff_t>(-n, before);
    t_s_ = std::max(0.0, *it);
  }
}

double ReplayClock::advance(double dt_wall_s) {
  if (!playing_ || duration_s_ <= 0.0) return t_s_;
  double next;
  if (max_mode_) {
    auto it = std::upper_bound(grid_.begin(), grid_.end(), t_s_ + 1e-9);
    if (it == grid_.end()) {
      next = duration_s_;
    } else {
      it += std::min<std::ptrdiff_t>(kMaxModeSamplesPerFrame - 1, (grid_.end() - it) - 1);
      next = *it;
    }
  } else {
    const double dt = std::clamp(dt_wall_s, 0.0, kMaxWallStep_s);
    next = t_s_ + dt * speed_;
  }
  if (limit_s_ && next >= end_s() && end_s() < duration_s_) {  // an unanswered question: wait there
    t_s_ = end_s();
    playing_ = false;
    return t_s_;
  }
  if (next >= duration_s_) {
    if (loop_) {
      next = max_mode_ ? 0.0 : std::fmod(next, duration_s_);
    } else {
      next = duration_s_;
      playing_ = false;
    }
  }
  t_s_ = next;
  return t_s_;
}

const char* speed_label(double speed, bool max_mode) {
  if (max_mode) return "max";
  static char buf[16];
  if (speed < 1.0)
    std::snprintf(buf, sizeof buf, "%gx", speed);
  else
    std::snprintf(buf, sizeof buf, "%.0fx", speed);
  return buf;
}

}  // namespace gyropanel::session
