#pragma once
// The one pattern for work off the UI thread: a single background thread that runs the newest
// task. A task submitted while another waits replaces it (the waiting one never runs); the task
// running is told through its stop flag that a newer one came, and should return early. The
// background simulation and the convergence study both run on it.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>

namespace gyropanel::session {

class BackgroundWorker {
 public:
  // stop is set once a newer task is submitted, cancel() is called, or the worker is destroyed.
  using Task = std::function<void(const std::atomic<bool>& stop)>;

  BackgroundWorker();
  ~BackgroundWorker();  // stops the running task, drops the waiting one, joins the thread
  BackgroundWorker(const BackgroundWorker&) = delete;
  BackgroundWorker& operator=(const BackgroundWorker&) = delete;

  // Queues task (replacing one not started yet, which counts as dropped) and asks the running
  // one to stop. Returns the task's number: 1, 2, ...
  std::uint64_t submit(Task task);
  // Asks the running task to stop and drops the waiting one; returns at once. True when a
  // waiting task was dropped (it will never run).
  bool cancel();
  // Blocks until no task is waiting or running.
  void wait_idle();
  bool busy() const;              // a task is waiting or running
  std::uint64_t dropped() const;  // tasks replaced before they started

 private:
  void loop();

  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::optional<Task> queued_;
  std::uint64_t submitted_ = 0;
  std::uint64_t dropped_ = 0;
  bool running_ = false;
  bool quit_ = false;
  std::atomic<bool> stop_{false};  // the running task's flag
  std::thread thread_;             // last: started once the rest exists
};

}  // namespace gyropanel::session
