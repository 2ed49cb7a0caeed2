#include "gyropanel/session/convergence_job.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

namespace gyropanel::session {
namespace {

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

constexpr std::int64_t kPublishEveryNs = 50'000'000;

}  // namespace

ConvergenceJob::~ConvergenceJob() { cancel(); }

void ConvergenceJob::start(FlightPlan plan, Integrator integrator, std::vector<int> steps, unsigned threads) {
  cancel();
  worker_.wait_idle();
  plan_ = std::move(plan);
  integrator_ = integrator;
  steps_ = std::move(steps);
  rows_.assign(steps_.size(), ConvergenceRow{});
  work_total_ = 0;
  for (int s : steps_) work_total_ += std::uint64_t(std::max(s, 1));
  work_done_ = 0;
  rows_done_ = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    done_.assign(steps_.size(), 0);
    auto empty = std::make_shared<ConvergenceStudy>();
    empty->integrator = integrator_;
    snapshot_ = empty;
    last_publish_ns_ = now_ns();
  }
  version_.fetch_add(1, std::memory_order_release);
  state_ = State::Running;
  worker_.submit([this, threads](const std::atomic<bool>& stop) { run(std::max(1u, threads), stop); });
}

void ConvergenceJob::cancel() {
  if (state_.load() != State::Running) return;
  // Not started yet: it never will, so it ends here; a running study ends itself.
  if (worker_.cancel()) state_.store(State::Cancelled, std::memory_order_release);
}

void ConvergenceJob::wait() { worker_.wait_idle(); }

ConvergenceJob::Status ConvergenceJob::poll() const {
  Status s;
  s.state = state_.load(std::memory_order_acquire);
  s.rows_total = steps_.size();
  s.rows_done = rows_done_.load(std::memory_order_relaxed);
  s.progress = work_total_ ? double(work_done_.load(std::memory_order_relaxed)) / double(work_total_)
                           : (s.state == State::Done ? 1.0 : 0.0);
  if (s.state == State::Done) s.progress = 1.0;
  return s;
}

std::shared_ptr<const ConvergenceStudy> ConvergenceJob::snapshot() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return snapshot_;
}

void ConvergenceJob::run(unsigned threads, const std::atomic<bool>& stop) {
  exact_ = integrate_final(plan_, SimOptions{1, Integrator::Exact});
  std::atomic<std::size_t> next{0};
  // Step-list order, so a plot of the rows so far fills in from the left.
  auto worker = [&] {
    for (std::size_t i; !stop.load(std::memory_order_relaxed) && (i = next.fetch_add(1)) < steps_.size();) {
      ConvergenceRow row;
      row.steps = steps_[i];
      row.result = integrate_final(plan_, SimOptions{row.steps, integrator_});
      row.error_m = distance_m(row.result.position, exact_.position);
      rows_[i] = row;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        done_[i] = 1;
      }
      work_done_.fetch_add(std::uint64_t(std::max(row.steps, 1)), std::memory_order_relaxed);
      rows_done_.fetch_add(1, std::memory_order_relaxed);
      publish(false);
    }
  };
  std::vector<std::thread> helpers;
  for (unsigned t = 1; t < threads; ++t) helpers.emplace_back(worker);
  worker();
  for (auto& t : helpers) t.join();
  const bool cancelled = stop.load();
  publish(true);
  state_.store(cancelled ? State::Cancelled : State::Done, std::memory_order_release);
}

void ConvergenceJob::publish(bool final) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::int64_t t = now_ns();
  if (!final && t - last_publish_ns_ < kPublishEveryNs) return;
  last_publish_ns_ = t;
  auto study = std::make_shared<ConvergenceStudy>();
  study->integrator = integrator_;
  study->exact = exact_;
  study->rows.reserve(rows_.size());
  for (std::size_t i = 0; i < rows_.size(); ++i)
    if (done_[i]) study->rows.push_back(rows_[i]);
  // Orders only for the complete study: between rows that are not neighbours in the step
  // list they would mean something else.
  if (final && study->rows.size() == rows_.size()) compute_orders(*study);
  snapshot_ = std::move(study);
  version_.fetch_add(1, std::memory_order_release);
}

bool FlightConvergence::stale(const std::shared_ptr<const Trajectory>& trajectory, Integrator integrator) const {
  return studied_.lock() != trajectory || integrator_ != int(integrator);
}

void FlightConvergence::follow(const std::shared_ptr<const Trajectory>& trajectory, bool preview, Integrator integrator,
                               const StepsFor& steps_for) {
  if (!trajectory || preview || !stale(trajectory, integrator)) return;
  job_.start(trajectory->plan(), integrator, steps_for(trajectory->plan(), integrator), 1);
  studied_ = trajectory;
  integrator_ = int(integrator);
  ++starts_;
}

}  // namespace gyropanel::session
