// Steps per second of each scheme, the seed's Table 2, and the convergence sweep of flight 1.
// Run: build/bench/kinematics_bench [--benchmark_filter=...]  (see docs/performance.md)
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "gyropanel/model/aircraft_profile.hpp"
#include "gyropanel/model/convergence.hpp"
#include "gyropanel/model/embedded.hpp"
#include "gyropanel/model/kinematics.hpp"
#include "gyropanel/model/table_reader.hpp"
#include "gyropanel/model/trajectory.hpp"

namespace {

using namespace gyropanel;

FlightPlan seed_flight(int n) {
  const std::string name = "flights/flight" + std::to_string(n) + ".csv";
  return *read_table_text(*embedded_file(name), name).plan;
}

enum class Way { ClosedForm, Stepped, Direct };

void final_position(benchmark::State& state, Integrator scheme, Way way) {
  const FlightPlan plan = seed_flight(1);
  const SimOptions options{int(state.range(0)), scheme};
  for (auto _ : state) {
    FinalPosition r = way == Way::Direct    ? integrate_final_direct(plan, options)
                      : way == Way::Stepped ? integrate_final_stepped(plan, options)
                                            : integrate_final(plan, options);
    benchmark::DoNotOptimize(r);
  }
  const double steps = double(plan.maneuver_count()) * options.steps_per_maneuver;
  state.counters["steps/s"] = benchmark::Counter(steps, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["maneuvers"] = plan.maneuver_count();
}

// Euler summed in closed form per maneuver: the same time at every n_p.
void BM_EulerClosedForm(benchmark::State& s) { final_position(s, Integrator::Euler, Way::ClosedForm); }
// The blocked, vectorised kernel, one step at a time.
void BM_EulerFinal(benchmark::State& s) { final_position(s, Integrator::Euler, Way::Stepped); }
void BM_EulerDirect(benchmark::State& s) { final_position(s, Integrator::Euler, Way::Direct); }
void BM_Rk4Final(benchmark::State& s) { final_position(s, Integrator::Rk4, Way::Stepped); }
void BM_ExactPerStep(benchmark::State& s) { final_position(s, Integrator::Exact, Way::Direct); }
BENCHMARK(BM_EulerClosedForm)->Arg(10)->Arg(10000)->Arg(1000000000);
BENCHMARK(BM_EulerFinal)->Arg(10000)->Arg(1000000);
BENCHMARK(BM_EulerDirect)->Arg(10000);
BENCHMARK(BM_Rk4Final)->Arg(10000);
BENCHMARK(BM_ExactPerStep)->Arg(10000);

// The seed's Table 2: 3 flights x 7 maneuvers x 10 000 Euler steps, final positions.
void BM_SeedTable2(benchmark::State& state) {
  const std::vector<FlightPlan> plans{seed_flight(1), seed_flight(2), seed_flight(3)};
  for (auto _ : state)
    for (const FlightPlan& p : plans) {
      FinalPosition r = integrate_final(p, {10000, Integrator::Euler});
      benchmark::DoNotOptimize(r);
    }
}
BENCHMARK(BM_SeedTable2)->Unit(benchmark::kMicrosecond);

// The stored trajectory the app replays (samples, fuel, extents): per-step sin and cos.
void BM_TrajectoryEuler(benchmark::State& state) {
  const FlightPlan plan = seed_flight(1);
  for (auto _ : state) {
    Trajectory t(plan, default_aircraft_profile(), {10000, Integrator::Euler});
    benchmark::DoNotOptimize(t.summary());
  }
  state.counters["steps/s"] = benchmark::Counter(70000, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_TrajectoryEuler)->Unit(benchmark::kMillisecond);

// n_p = 1, 2, ..., 3000 of flight 1: 31.5 million Euler steps; Arg = threads.
void BM_ConvergenceSweep(benchmark::State& state) {
  const FlightPlan plan = seed_flight(1);
  std::vector<int> steps;
  for (int n = 1; n <= 3000; ++n) steps.push_back(n);
  for (auto _ : state) {
    ConvergenceStudy s = run_convergence(plan, Integrator::Euler, steps, unsigned(state.range(0)));
    benchmark::DoNotOptimize(s.rows.data());
  }
  state.counters["steps/s"] = benchmark::Counter(7.0 * 3000 * 3001 / 2, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ConvergenceSweep)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same sweep of a 1000-maneuver table (turning 3 deg a leg, climbing and descending).
void BM_ConvergenceSweep1000Maneuvers(benchmark::State& state) {
  std::string text = "maneuver,v_hor_kmh,v_vert_kmh,heading_deg,duration_min\n0,0,0,0,0\n";
  for (int i = 1; i <= 1000; ++i)
    text += std::to_string(i) + ",180," + (i % 2 ? "3," : "-3,") + std::to_string(i * 3) + ",0.5\n";
  const FlightPlan plan = *read_table_text(text, "legs.csv").plan;
  std::vector<int> steps;
  for (int n = 1; n <= 3000; ++n) steps.push_back(n);
  for (auto _ : state) {
    ConvergenceStudy s = run_convergence(plan, Integrator::Euler, steps, unsigned(state.range(0)));
    benchmark::DoNotOptimize(s.rows.data());
  }
}
BENCHMARK(BM_ConvergenceSweep1000Maneuvers)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
