#pragma once
// Re-simulation off the UI thread: the editor asks for a trajectory after every edit, a
// single worker builds it, and only the newest request's result is handed back (results of
// requests overtaken by a later edit are dropped). No SDL, no ImGui.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "gyropanel/model/aircraft_profile.hpp"
#include "gyropanel/model/flight_plan.hpp"
#include "gyropanel/model/kinematics.hpp"
#include "gyropanel/model/trajectory.hpp"
#include "gyropanel/session/background_worker.hpp"
#include "gyropanel/session/flight_session.hpp"

namespace gyropanel::session {

// While editing, a trajectory holds at most this many samples: n_p is lowered for big tables
// (1000 maneuvers at n_p = 10 000 would be 10 million samples, seconds to build).
inline constexpr long long kEditorMaxSamples = 2'000'000;
// A trajectory of more than twice this many samples is first built coarse, with at most this
// many (about 15 ms here), so the panel follows an edit within a frame or two; the full one
// replaces it when it is ready (about 0.6 s for 2 million samples on this machine).
inline constexpr long long kPreviewMaxSamples = 50'000;

// n_p for a table of `maneuvers` maneuvers: `requested`, or less so that
// maneuvers x n_p + 1 <= max_samples (at least 1).
int steps_within_budget(int maneuvers, int requested, long long max_samples = kEditorMaxSamples);

struct SimJob {
  FlightPlan plan;
  AircraftProfile profile;
  SimOptions options;           // steps_per_maneuver already within the budget
  int steps_requested = 0;      // what the user asked for (--steps), for the read-out
  int preview_steps = 0;        // > 0 and < options' n_p: a coarse result first, at this n_p
  InstrumentSetup instruments;  // the instruments are built with the trajectory (ideal ones for a preview)
  ViewsBuilder with_views;      // set: build the analysis views' data too, with it
  int tag = 0;                  // the caller's: why it was asked (passed back in the result)
};

struct SimResult {
  std::uint64_t generation = 0;
  int tag = 0;
  std::shared_ptr<const Trajectory> trajectory;
  std::shared_ptr<RealInstruments> instruments;  // of that trajectory; hand it to one thread
  std::vector<double> sample_times;              // the step grid, for ReplayClock::reset
  // When the job asked for them: the trajectory comes first with views_pending set, then
  // the same trajectory again with its views (and no sample grid when the first was taken).
  std::shared_ptr<const TrajectoryViews> views;
  bool views_pending = false;
  int steps_per_maneuver = 0;  // n_p used
  int steps_requested = 0;
  bool preview = false;   // the coarse first pass; the full result follows
  double build_ms = 0.0;  // time on the worker (views_ms of it for the views)
  double views_ms = 0.0;
  double latency_ms = 0.0;  // from request() to the result being ready
};

class BackgroundSimulator {
 public:
  BackgroundSimulator() = default;
  ~BackgroundSimulator() = default;  // waits for the job in progress, drops the queued one
  BackgroundSimulator(const BackgroundSimulator&) = delete;
  BackgroundSimulator& operator=(const BackgroundSimulator&) = delete;

  // Queues a job, replacing one not started yet; returns its generation (1, 2, ...).
  std::uint64_t request(SimJob job);
  // The newest request's newest result (its preview, then its full result), once each,
  // when ready; never waits.
  std::optional<SimResult> take();
  // True until the newest request's full result is ready (a job queued or running for it).
  bool busy() const;
  // Waits until the newest request's full result is ready (or taken); false on timeout.
  bool wait(std::chrono::milliseconds timeout) const;

  std::uint64_t latest_generation() const;
  std::uint64_t dropped() const;  // results thrown away because a newer request came

  // Builds a result on the calling thread (the first load, the tests).
  static SimResult run(const SimJob& job, int steps_per_maneuver = 0);

 private:
  // One job on the worker: its trajectory (a coarse one first when asked), then its views.
  void work(const SimJob& job, std::uint64_t generation, std::chrono::steady_clock::time_point asked,
            const std::atomic<bool>& stop);

  mutable std::mutex mutex_;
  mutable std::condition_variable cv_;
  std::uint64_t requested_ = 0;  // newest generation asked for
  std::optional<SimResult> ready_;
  std::uint64_t finished_ = 0;  // newest generation whose full result was published
  std::uint64_t dropped_ = 0;   // results that came after a newer request
  BackgroundWorker worker_;     // last: its thread stops before the rest goes
};

}  // namespace gyropanel::session
