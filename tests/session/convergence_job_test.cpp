// The convergence study in the background (the seed's Figures 15-17): it never blocks the
// caller, and the finished study equals run_convergence's.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "gyropanel/model/aircraft_profile.hpp"
#include "gyropanel/session/convergence_job.hpp"
#include "support/plan_builders.hpp"

namespace gyropanel::session {
namespace {

void expect_same_study(const ConvergenceStudy& a, const ConvergenceStudy& b) {
  EXPECT_EQ(a.integrator, b.integrator);
  EXPECT_EQ(a.exact.position.x, b.exact.position.x);
  EXPECT_EQ(a.exact.position.y, b.exact.position.y);
  EXPECT_EQ(a.exact.position.z, b.exact.position.z);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    const ConvergenceRow &r = a.rows[i], &s = b.rows[i];
    ASSERT_EQ(r.steps, s.steps) << i;
    EXPECT_EQ(r.result.position.x, s.result.position.x) << i;
    EXPECT_EQ(r.result.position.y, s.result.position.y) << i;
    EXPECT_EQ(r.result.position.z, s.result.position.z) << i;
    EXPECT_EQ(r.result.path_length_m, s.result.path_length_m) << i;
    EXPECT_EQ(r.error_m, s.error_m) << i;
    EXPECT_EQ(r.order.has_value(), s.order.has_value()) << i;
    if (r.order && s.order) {
      EXPECT_EQ(*r.order, *s.order) << i;
    }
  }
  ASSERT_EQ(a.observed_order.has_value(), b.observed_order.has_value());
  if (a.observed_order) {
    EXPECT_EQ(*a.observed_order, *b.observed_order);
  }
}

// A study heavy enough to run for a while: RK4 steps (Euler is summed in closed form, the
// same cost at every n_p), each n_p costing n_p steps a maneuver.
std::vector<int> heavy_steps() { return std::vector<int>(12, 400'000); }

TEST(ConvergenceJob, FinishedStudyEqualsRunConvergence) {
  const FlightPlan plan = test::bundled_flight("flight1.csv");
  for (Integrator integrator : {Integrator::Euler, Integrator::Rk4, Integrator::Exact}) {
    for (unsigned threads : {1u, 2u}) {
      std::vector<int> steps;
      for (int n = 1; n <= 300; n += 7) steps.push_back(n);
      steps.push_back(50);  // out of order and repeated, as a user's list may be
      steps.push_back(3000);
      ConvergenceJob job;
      job.start(plan, integrator, steps, threads);
      job.wait();
      const auto st = job.poll();
      EXPECT_EQ(st.state, ConvergenceJob::State::Done);
      EXPECT_EQ(st.progress, 1.0);
      EXPECT_EQ(st.rows_done, steps.size());
      expect_same_study(*job.snapshot(), run_convergence(plan, integrator, steps, 1));
    }
  }
}

TEST(ConvergenceJob, EulerIsFirstOrder) {
  ConvergenceJob job;
  job.start(test::bundled_flight("flight2.csv"), Integrator::Euler, {1000, 2000, 4000});
  job.wait();
  ASSERT_TRUE(job.snapshot()->observed_order);
  EXPECT_NEAR(*job.snapshot()->observed_order, 1.0, 0.02);
}

TEST(ConvergenceJob, StartReturnsAtOnceAndPollNeverWaits) {
  ConvergenceJob job;
  job.start(test::bundled_flight("flight3.csv"), Integrator::Rk4, heavy_steps());
  // A start() that ran the sweep itself would come back with the study finished.
  EXPECT_TRUE(job.poll().running());
  // Poll like a 60 Hz frame loop: progress only goes up. (Wall-clock speed is not asserted
  // here: a loaded CI machine would make such a test flaky.)
  double last = -1.0;
  int polls = 0;
  for (;;) {
    const auto s = job.poll();
    auto snap = job.snapshot();
    ASSERT_TRUE(snap);
    EXPECT_GE(s.progress, last);
    EXPECT_LE(snap->rows.size(), s.rows_total);
    last = s.progress;
    ++polls;
    if (!s.running()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(16));
  }
  EXPECT_GT(polls, 3);  // it really ran in the background
  EXPECT_EQ(job.poll().state, ConvergenceJob::State::Done);
  EXPECT_EQ(job.poll().progress, 1.0);
  EXPECT_EQ(job.snapshot()->rows.size(), heavy_steps().size());
}

TEST(ConvergenceJob, CancelStopsAfterTheCurrentRun) {
  ConvergenceJob job;
  job.start(test::bundled_flight("flight1.csv"), Integrator::Rk4, heavy_steps());
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  job.cancel();
  job.wait();
  const auto s = job.poll();
  EXPECT_EQ(s.state, ConvergenceJob::State::Cancelled);
  EXPECT_LT(s.rows_done, heavy_steps().size());
  EXPECT_LT(s.progress, 1.0);
  // What was finished is right; the orders of an incomplete study are not given.
  const auto snap = job.snapshot();
  EXPECT_EQ(snap->rows.size(), s.rows_done);
  EXPECT_FALSE(snap->observed_order);
  const FinalPosition want =
      integrate_final(test::bundled_flight("flight1.csv"), SimOptions{heavy_steps()[0], Integrator::Rk4});
  for (const ConvergenceRow& r : snap->rows) EXPECT_EQ(r.result.position.x, want.position.x);
}

TEST(ConvergenceJob, CanBeRestartedAndDestroyedWhileRunning) {
  const FlightPlan plan = test::bundled_flight("flight2.csv");
  {
    ConvergenceJob job;
    job.start(plan, Integrator::Rk4, heavy_steps());
    job.start(plan, Integrator::Rk4, {10, 100});  // the first is cancelled
    job.wait();
    expect_same_study(*job.snapshot(), run_convergence(plan, Integrator::Rk4, {10, 100}, 1));
    job.start(plan, Integrator::Rk4, heavy_steps());
  }  // destroyed while running: cancels and joins, no crash, no leak
  ConvergenceJob idle;
  EXPECT_EQ(idle.poll().state, ConvergenceJob::State::Idle);
  EXPECT_FALSE(idle.snapshot());
  idle.cancel();
  idle.wait();  // nothing to wait for
}

std::vector<int> few_steps(const FlightPlan&, Integrator) { return {1, 2, 4, 8}; }

std::shared_ptr<const Trajectory> flight1_trajectory() {
  return std::make_shared<const Trajectory>(test::bundled_flight("flight1.csv"), default_aircraft_profile(),
                                            SimOptions{10});
}

TEST(FlightConvergence, StartsOnceForAFlightAndSchemeAndAgainWhenEitherChanges) {
  FlightConvergence study;
  const auto flight = flight1_trajectory();
  study.follow(flight, false, Integrator::Euler, few_steps);
  study.follow(flight, false, Integrator::Euler, few_steps);  // the next frame
  EXPECT_EQ(study.starts(), 1u);
  study.wait();
  EXPECT_EQ(study.poll().state, ConvergenceJob::State::Done);
  EXPECT_EQ(study.snapshot()->rows.size(), 4u);
  study.follow(flight, false, Integrator::Rk4, few_steps);
  EXPECT_EQ(study.starts(), 2u);
  EXPECT_EQ(study.snapshot()->integrator, Integrator::Rk4);
  const auto edited = flight1_trajectory();  // an edit: a new trajectory
  EXPECT_TRUE(study.stale(edited, Integrator::Rk4));
  study.follow(edited, false, Integrator::Rk4, few_steps);
  EXPECT_EQ(study.starts(), 3u);
  EXPECT_FALSE(study.stale(edited, Integrator::Rk4));
}

TEST(FlightConvergence, LeavesACoarsePreviewAloneAndRunsAgainWhenAsked) {
  FlightConvergence study;
  const auto flight = flight1_trajectory();
  study.follow(flight, false, Integrator::Euler, few_steps);
  study.wait();
  const auto preview = flight1_trajectory();
  study.follow(preview, true, Integrator::Euler, few_steps);
  EXPECT_EQ(study.starts(), 1u);  // the full trajectory follows: the last study stays on show
  EXPECT_EQ(study.snapshot()->rows.size(), 4u);
  study.run_again();
  study.follow(flight, false, Integrator::Euler, few_steps);
  EXPECT_EQ(study.starts(), 2u);
}

}  // namespace
}  // namespace gyropanel::session
