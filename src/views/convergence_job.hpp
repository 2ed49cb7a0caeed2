#pragma once
// The step-convergence study (the seed's Figures 14-17) computed in the background, so the
// app never stalls: start() returns at once, poll() reads atomics only, snapshot() hands out
// the rows finished so far. The finished study equals gyropanel::run_convergence's.
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "gyropanel/convergence.hpp"
#include "gyropanel/flight_plan.hpp"

namespace gyropanel::views {

// The seed's sweep: every n_p from 1 to 3000.
std::vector<int> seed_step_sweep();

class ConvergenceJob {
 public:
  enum class State { Idle, Running, Done, Cancelled };
  struct Status {
    State state = State::Idle;
    double progress = 0.0;          // 0 ... 1, by work done (a run costs n_p steps)
    std::size_t rows_done = 0, rows_total = 0;
    bool running() const { return state == State::Running; }
  };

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
  void run(unsigned threads);
  void publish(bool final);

  FlightPlan plan_;
  Integrator integrator_ = Integrator::Euler;
  std::vector<int> steps_;
  std::vector<ConvergenceRow> rows_;
  std::vector<std::uint8_t> done_;   // per row, guarded by mutex_
  FinalPosition exact_;

  std::thread worker_;
  std::atomic<bool> cancel_{false};
  std::atomic<State> state_{State::Idle};
  std::atomic<std::uint64_t> work_done_{0};
  std::atomic<std::size_t> rows_done_{0};
  std::uint64_t work_total_ = 0;
  std::atomic<std::uint64_t> version_{0};

  mutable std::mutex mutex_;         // guards done_, snapshot_ and last_publish_ns_
  std::shared_ptr<const ConvergenceStudy> snapshot_;
  std::int64_t last_publish_ns_ = 0;
};

// The observed order of every row against the previous one and of the study, exactly as
// run_convergence computes them.
void compute_orders(ConvergenceStudy& study);

}  // namespace gyropanel::views
