#pragma once
// The step-convergence study (the seed's Figures 14-17) computed in the background, so the
// app never stalls: start() returns at once, poll() reads atomics only, snapshot() hands out
// the rows finished so far. The finished study equals gyropanel::run_convergence's.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

#include "gyropanel/model/convergence.hpp"
#include "gyropanel/model/flight_plan.hpp"
#include "gyropanel/model/trajectory.hpp"
#include "gyropanel/session/background_worker.hpp"

namespace gyropanel::session {

class ConvergenceJob {
 public:
  using State = ConvergenceProgress::State;
  using Status = ConvergenceProgress;

  ConvergenceJob() = default;
  ~ConvergenceJob();  // cancels and waits for the worker
  ConvergenceJob(const ConvergenceJob&) = delete;
  ConvergenceJob& operator=(const ConvergenceJob&) = delete;

  // Starts the study of plan with integrator over steps on `threads` background threads
  // (1 leaves the other core to the replay). A running job is cancelled first, which waits
  // for the n_p it is computing (milliseconds for the seed's sweep).
  void start(FlightPlan plan, Integrator integrator, std::vector<int> steps, unsigned threads = 1);
  // Asks the job to stop and returns at once; it stops after the n_p it is computing.
  void cancel();
  // Blocks until the job has ended (for tests and the headless render command).
  void wait();

  Status poll() const;
  // The rows finished so far, in step-list order (orders unset while running), or the whole
  // study once done. Never null after start(); published at most every 50 ms while running.
  std::shared_ptr<const ConvergenceStudy> snapshot() const;
  std::uint64_t version() const { return version_.load(std::memory_order_acquire); }

 private:
  void run(unsigned threads, const std::atomic<bool>& stop);
  void publish(bool final);

  FlightPlan plan_;
  Integrator integrator_ = Integrator::Euler;
  std::vector<int> steps_;
  std::vector<ConvergenceRow> rows_;
  std::vector<std::uint8_t> done_;  // per row, guarded by mutex_
  FinalPosition exact_;

  std::atomic<State> state_{State::Idle};
  std::atomic<std::uint64_t> work_done_{0};
  std::atomic<std::size_t> rows_done_{0};
  std::uint64_t work_total_ = 0;
  std::atomic<std::uint64_t> version_{0};

  mutable std::mutex mutex_;  // guards done_, snapshot_ and last_publish_ns_
  std::shared_ptr<const ConvergenceStudy> snapshot_;
  std::int64_t last_publish_ns_ = 0;
  BackgroundWorker worker_;  // last: its thread stops before the rest goes
};

// The convergence study of the flight on show, for a view that follows the replay: its
// lifecycle lives here, not in the drawing code. follow() starts the study for a trajectory
// and scheme it has not studied (cancelling the one running), leaves a coarse preview alone
// (the full trajectory follows), and keeps the last study on show until a new one has rows.
class FlightConvergence {
 public:
  using StepsFor = std::function<std::vector<int>(const FlightPlan&, Integrator)>;

  // Every frame the study is shown: a new trajectory or scheme starts it again.
  void follow(const std::shared_ptr<const Trajectory>& trajectory, bool preview, Integrator integrator,
              const StepsFor& steps_for);
  // The study is out of date for this trajectory and scheme (follow() would start it).
  bool stale(const std::shared_ptr<const Trajectory>& trajectory, Integrator integrator) const;
  void cancel() { job_.cancel(); }
  // Forgets the study: the next follow() starts it again.
  void run_again() { studied_.reset(); }
  void wait() { job_.wait(); }
  ConvergenceProgress poll() const { return job_.poll(); }
  std::shared_ptr<const ConvergenceStudy> snapshot() const { return job_.snapshot(); }
  std::uint64_t starts() const { return starts_; }

 private:
  ConvergenceJob job_;
  std::weak_ptr<const Trajectory> studied_;  // the trajectory the job was started for
  int integrator_ = -1;                      // as Integrator, -1 before the first start
  std::uint64_t starts_ = 0;
};

}  // namespace gyropanel::session
