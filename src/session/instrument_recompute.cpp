#include "gyropanel/session/instrument_recompute.hpp"

#include <utility>

namespace gyropanel::session {

std::uint64_t InstrumentRecompute::request(const RealInstruments& instruments, std::vector<PilotAction> actions) {
  auto copy = std::make_shared<RealInstruments>(instruments);
  pending_ = true;
  wanted_ = actions;
  std::lock_guard lock(mutex_);  // held while submitting: generations reach the worker in order
  const std::uint64_t g = ++requested_;
  worker_.submit([this, g, copy = std::move(copy), actions = std::move(actions)](const std::atomic<bool>&) mutable {
    const auto t0 = std::chrono::steady_clock::now();
    copy->set_pilot_actions(std::move(actions));  // cannot stop half way: a newer request waits for it
    Result r;
    r.generation = g;
    r.instruments = std::move(copy);
    r.computed_on = std::this_thread::get_id();
    r.compute_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::lock_guard result_lock(mutex_);
    if (g != requested_) return;  // overtaken while it ran
    ready_ = std::move(r);
    cv_.notify_all();
  });
  return g;
}

std::optional<InstrumentRecompute::Result> InstrumentRecompute::take() {
  std::lock_guard lock(mutex_);
  if (!ready_ || ready_->generation != requested_) return std::nullopt;
  std::optional<Result> r = std::move(ready_);
  ready_.reset();
  pending_ = false;
  wanted_.clear();
  return r;
}

void InstrumentRecompute::cancel() {
  worker_.cancel();
  std::lock_guard lock(mutex_);
  ++requested_;  // whatever is still running publishes for an older generation
  ready_.reset();
  pending_ = false;
  wanted_.clear();
  cv_.notify_all();
}

bool InstrumentRecompute::wait(std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  return cv_.wait_for(lock, timeout, [&] { return ready_ && ready_->generation == requested_; });
}

}  // namespace gyropanel::session
