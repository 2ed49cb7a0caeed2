// The one background-work pattern: the newest task wins, the running one is told to stop.
#include "gyropanel/session/background_worker.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

namespace gyropanel::session {
namespace {

using namespace std::chrono_literals;

// A task that runs until stopped (or released), recording that it ran.
struct Blocker {
  std::atomic<bool> started{false}, saw_stop{false}, release{false};
  BackgroundWorker::Task task() {
    return [this](const std::atomic<bool>& stop) {
      started = true;
      while (!stop && !release) std::this_thread::sleep_for(1ms);
      saw_stop = stop.load();
    };
  }
  void wait_started() {
    while (!started) std::this_thread::sleep_for(1ms);
  }
};

TEST(BackgroundWorker, ANewerTaskStopsTheRunningOneAndReplacesTheWaitingOne) {
  BackgroundWorker w;
  Blocker first;
  w.submit(first.task());
  first.wait_started();
  std::vector<int> ran;
  std::mutex m;
  const auto record = [&](int n) {
    return [&, n](const std::atomic<bool>&) {
      std::lock_guard lock(m);
      ran.push_back(n);
    };
  };
  w.submit(record(2));  // asks the first to stop; waits
  w.submit(record(3));  // replaces 2 before it starts
  w.wait_idle();
  EXPECT_TRUE(first.saw_stop);
  EXPECT_EQ(ran, std::vector<int>{3});
  EXPECT_EQ(w.dropped(), 1u);
  EXPECT_FALSE(w.busy());
}

TEST(BackgroundWorker, CancelDropsTheWaitingTaskAndSaysSo) {
  BackgroundWorker w;
  Blocker running;
  w.submit(running.task());
  running.wait_started();
  std::atomic<bool> second_ran{false};
  w.submit([&](const std::atomic<bool>&) { second_ran = true; });
  EXPECT_TRUE(w.cancel());  // the waiting one was dropped
  w.wait_idle();
  EXPECT_TRUE(running.saw_stop);
  EXPECT_FALSE(second_ran);
  EXPECT_FALSE(w.cancel());  // nothing waits now
}

TEST(BackgroundWorker, ATaskLeftAloneRunsToItsEndWithoutAStop) {
  BackgroundWorker w;
  Blocker b;
  w.submit(b.task());
  b.wait_started();
  EXPECT_TRUE(w.busy());
  b.release = true;
  w.wait_idle();
  EXPECT_FALSE(b.saw_stop);
}

TEST(BackgroundWorker, DestroyingItStopsTheRunningTask) {
  Blocker b;
  {
    BackgroundWorker w;
    w.submit(b.task());
    b.wait_started();
  }  // would hang here if the task were not told to stop
  EXPECT_TRUE(b.saw_stop);
}

}  // namespace
}  // namespace gyropanel::session
