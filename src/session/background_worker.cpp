#include "gyropanel/session/background_worker.hpp"

namespace gyropanel::session {

BackgroundWorker::BackgroundWorker() : thread_([this] { loop(); }) {}

BackgroundWorker::~BackgroundWorker() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
    queued_.reset();
    stop_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

std::uint64_t BackgroundWorker::submit(Task task) {
  std::uint64_t n;
  {
    std::lock_guard lock(mutex_);
    n = ++submitted_;
    if (queued_) ++dropped_;  // overtaken before it started
    queued_ = std::move(task);
    if (running_) stop_ = true;
  }
  cv_.notify_all();
  return n;
}

bool BackgroundWorker::cancel() {
  std::lock_guard lock(mutex_);
  const bool dropped = queued_.has_value();
  queued_.reset();
  if (running_) stop_ = true;
  return dropped;
}

void BackgroundWorker::wait_idle() {
  std::unique_lock lock(mutex_);
  cv_.wait(lock, [&] { return !queued_ && !running_; });
}

bool BackgroundWorker::busy() const {
  std::lock_guard lock(mutex_);
  return queued_.has_value() || running_;
}

std::uint64_t BackgroundWorker::dropped() const {
  std::lock_guard lock(mutex_);
  return dropped_;
}

void BackgroundWorker::loop() {
  std::unique_lock lock(mutex_);
  for (;;) {
    cv_.wait(lock, [&] { return quit_ || queued_; });
    if (quit_) return;
    Task task = std::move(*queued_);
    queued_.reset();
    stop_ = false;
    running_ = true;
    lock.unlock();
    task(stop_);
    task = nullptr;  // its captures go before the worker reports idle
    lock.lock();
    running_ = false;
    cv_.notify_all();
  }
}

}  // namespace gyropanel::session
