#include "gyropanel/session/background_sim.hpp"

#include <algorithm>

namespace gyropanel::session {

int steps_within_budget(int maneuvers, int requested, long long max_samples) {
  requested = std::max(1, requested);
  if (maneuvers <= 0) return requested;
  const long long fit = (max_samples - 1) / maneuvers;
  return int(std::clamp<long long>(fit, 1, requested));
}

std::uint64_t BackgroundSimulator::request(SimJob job) {
  std::lock_guard lock(mutex_);  // held while submitting: generations reach the worker in order
  const std::uint64_t g = ++requested_;
  const auto asked = std::chrono::steady_clock::now();
  worker_.submit([this, job = std::move(job), g, asked](const std::atomic<bool>& stop) { work(job, g, asked, stop); });
  return g;
}

std::optional<SimResult> BackgroundSimulator::take() {
  std::lock_guard lock(mutex_);
  if (!ready_ || ready_->generation != requested_) return std::nullopt;
  std::optional<SimResult> r = std::move(ready_);
  ready_.reset();
  return r;
}

bool BackgroundSimulator::busy() const {
  // Not the worker's own flag: it stays up for the instant after the last result is published,
  // and a caller that has waited for that result must see the simulator idle.
  std::lock_guard lock(mutex_);
  return finished_ != requested_;
}

bool BackgroundSimulator::wait(std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  return cv_.wait_for(lock, timeout, [&] { return requested_ != 0 && finished_ == requested_; });
}

std::uint64_t BackgroundSimulator::latest_generation() const {
  std::lock_guard lock(mutex_);
  return requested_;
}

std::uint64_t BackgroundSimulator::dropped() const {
  std::lock_guard lock(mutex_);
  return dropped_ + worker_.dropped();
}

SimResult BackgroundSimulator::run(const SimJob& job, int steps_per_maneuver) {
  const auto t0 = std::chrono::steady_clock::now();
  SimResult r;
  r.tag = job.tag;
  SimOptions options = job.options;
  if (steps_per_maneuver > 0) options.steps_per_maneuver = steps_per_maneuver;
  r.steps_per_maneuver = options.steps_per_maneuver;
  r.preview = options.steps_per_maneuver < job.options.steps_per_maneuver;
  r.steps_requested = job.steps_requested ? job.steps_requested : job.options.steps_per_maneuver;
  auto t = std::make_shared<const Trajectory>(job.plan, job.profile, options);
  r.sample_times.reserve(t->samples().size());
  for (const Sample& s : t->samples()) r.sample_times.push_back(s.t_s);
  // The real instruments step through the whole flight (about a second per 10 hours): the
  // coarse preview, there to follow an edit within a frame or two, shows the ideal ones and
  // the full result brings the real ones.
  InstrumentSetup setup = job.instruments;
  if (r.preview) setup.mode = InstrumentMode::Ideal;
  r.instruments = make_instruments(t, setup);
  r.trajectory = std::move(t);
  r.views_pending = bool(job.with_views);
  r.build_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

void BackgroundSimulator::work(const SimJob& job, std::uint64_t g, std::chrono::steady_clock::time_point asked,
                               const std::atomic<bool>& stop) {
  const bool two_passes = job.preview_steps > 0 && job.preview_steps < job.options.steps_per_maneuver;
  for (int pass = two_passes ? 0 : 1; pass < 2; ++pass) {
    SimResult r = run(job, pass == 0 ? job.preview_steps : 0);
    r.generation = g;
    r.latency_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - asked).count();
    std::unique_lock lock(mutex_);
    if (g != requested_) {  // an edit came while it ran
      ++dropped_;
      return;
    }
    // The trajectory first (the instruments follow at once), then its views' data.
    const std::shared_ptr<const Trajectory> trajectory = r.trajectory;
    SimResult with_views;
    if (job.with_views) {
      with_views = r;  // the same result, without the sample grid (it goes with the first)
      with_views.sample_times = {};
    }
    ready_ = std::move(r);
    if (pass == 1 && !job.with_views) finished_ = g;
    cv_.notify_all();
    if (stop) return;  // no more for a table already edited again
    if (!job.with_views) continue;
    lock.unlock();
    const auto v0 = std::chrono::steady_clock::now();
    with_views.views = job.with_views(*trajectory);
    with_views.views_pending = false;
    const auto v1 = std::chrono::steady_clock::now();
    with_views.views_ms = std::chrono::duration<double, std::milli>(v1 - v0).count();
    with_views.latency_ms = std::chrono::duration<double, std::milli>(v1 - asked).count();
    lock.lock();
    if (g != requested_) {
      ++dropped_;
      return;
    }
    // Not taken yet: one result with both.
    if (ready_ && ready_->generation == g && ready_->trajectory == trajectory)
      with_views.sample_times = std::move(ready_->sample_times);
    ready_ = std::move(with_views);
    if (pass == 1) finished_ = g;
    cv_.notify_all();
    if (stop) return;
  }
}

}  // namespace gyropanel::session
