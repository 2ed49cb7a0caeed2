#pragma once
// The panel's real instruments recomputed after a pilot action (a knob), off the UI thread.
// RealInstruments::set_pilot_actions steps the instruments again from the action's time to the
// end of the flight (a third of a second from the middle of a 10-hour flight): here a copy does
// it on a background worker while the caller keeps showing the instruments it has, and take()
// hands the new ones over once they are ready. The newest request wins; one overtaken before
// it started never runs. The result is set_pilot_actions' own, so it is bit for bit what a
// synchronous recompute gives.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "gyropanel/model/real_instruments.hpp"
#include "gyropanel/session/background_worker.hpp"

namespace gyropanel::session {

class InstrumentRecompute {
 public:
  struct Result {
    std::uint64_t generation = 0;
    std::shared_ptr<RealInstruments> instruments;  // hand it to one thread
    std::thread::id computed_on;                   // the thread that stepped them
    double compute_ms = 0.0;
  };

  InstrumentRecompute() = default;
  ~InstrumentRecompute() = default;  // waits for the recompute in progress
  InstrumentRecompute(const InstrumentRecompute&) = delete;
  InstrumentRecompute& operator=(const InstrumentRecompute&) = delete;

  // A copy of `instruments` (taken here, in about a millisecond) with `actions`, recomputed on
  // the worker. Returns the request's generation (1, 2, ...).
  std::uint64_t request(const RealInstruments& instruments, std::vector<PilotAction> actions);
  // The newest request's result, once, when ready; never waits.
  std::optional<Result> take();
  // A request whose result has not been taken yet, and the actions it asked for.
  bool pending() const { return pending_; }
  const std::vector<PilotAction>& wanted_actions() const { return wanted_; }
  // Forgets every request (the flight changed): a result still coming is dropped.
  void cancel();
  // Until the newest request's result is ready; false on timeout (tests, measurements).
  bool wait(std::chrono::milliseconds timeout) const;

 private:
  mutable std::mutex mutex_;
  mutable std::condition_variable cv_;
  std::uint64_t requested_ = 0;  // newest generation asked for
  std::optional<Result> ready_;  // guarded by mutex_
  // The caller's thread only.
  bool pending_ = false;
  std::vector<PilotAction> wanted_;
  BackgroundWorker worker_;  // last: its thread stops before the rest goes
};

}  // namespace gyropanel::session
