// The table editor on a 1000-maneuver table: what one edit costs the UI thread, how long
// until the panel has a new trajectory (the coarse first pass, then the full one), and what
// swapping it into the replay costs. Real time: the simulation runs on the worker thread.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <thread>

#include "gyropanel/model/aircraft_profile.hpp"
#include "gyropanel/render/analysis_views.hpp"
#include "gyropanel/session/editor_session.hpp"

namespace {

using namespace gyropanel;
using namespace gyropanel::session;
using gyropanel::render::build_view_data;
using namespace std::chrono_literals;

struct Fixture {
  std::filesystem::path dir;
  std::string table;
  Fixture() {
    dir = std::filesystem::temp_directory_path() / ("gyropanel-editor-bench-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    table = (dir / "big.csv").string();
    std::ofstream f(table);
    f << "maneuver,v_hor_kmh,v_vert_kmh,heading_deg,duration_min,note\n0,0,0,0,0,start\n";
    for (int i = 1; i <= 1000; ++i) f << i << ",180," << (i % 2 ? 3 : -3) << "," << i * 3 << ",0.5,leg\n";
  }
  ~Fixture() { std::filesystem::remove_all(dir); }
  std::unique_ptr<EditorSession> session(bool views = false) const {
    EditorSession::Config c;
    c.profile = default_aircraft_profile();
    c.sim.steps_per_maneuver = 10000;  // the default n_p; lowered to 1999 (full) and 49 (coarse)
    c.recovery_dir = (dir / "recovery").string();
    auto ed = std::make_unique<EditorSession>(std::move(c));
    if (views) ed->want_view_data(build_view_data);
    ed->open(table);
    ed->wait_for_simulation(60s);
    ed->take_result();
    return ed;
  }
};

const Fixture& fixture() {
  static Fixture f;
  return f;
}

// The UI thread's share: the edit, its undo step and validating the 1000 rows.
void BM_EditOnTheUiThread(benchmark::State& state) {
  auto ed = fixture().session();
  int i = 0;
  for (auto _ : state) {
    ed->set_cell(500, 1, std::to_string(170 + (i++ % 20)));
    benchmark::DoNotOptimize(ed->validation().ok);
  }
  ed->wait_for_simulation(60s);
}
BENCHMARK(BM_EditOnTheUiThread)->Unit(benchmark::kMillisecond);

// From the edit to the first trajectory the panel can show (coarse: n_p 49, 49 001 samples).
void BM_EditToFirstTrajectory(benchmark::State& state) {
  auto ed = fixture().session();
  int i = 0;
  for (auto _ : state) {
    ed->set_cell(500, 1, std::to_string(170 + (i++ % 20)));
    std::optional<SimResult> r;
    while (!(r = ed->take_result())) std::this_thread::sleep_for(100us);
    state.counters["n_p"] = r->steps_per_maneuver;
    state.PauseTiming();
    ed->wait_for_simulation(60s);  // let the full pass finish outside the timing
    ed->take_result();
    state.ResumeTiming();
  }
}
BENCHMARK(BM_EditToFirstTrajectory)->Unit(benchmark::kMillisecond)->UseRealTime();

// From the edit to the full trajectory (n_p 1999, 1 999 001 samples).
void BM_EditToFullTrajectory(benchmark::State& state) {
  auto ed = fixture().session();
  int i = 0;
  for (auto _ : state) {
    ed->set_cell(500, 1, std::to_string(170 + (i++ % 20)));
    ed->wait_for_simulation(60s);
    std::optional<SimResult> r = ed->take_result();
    state.counters["n_p"] = r ? r->steps_per_maneuver : 0;
  }
}
BENCHMARK(BM_EditToFullTrajectory)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

// The same with the analysis views' data (a view tab is open): series and thinned path too.
void BM_EditToFullTrajectoryWithViews(benchmark::State& state) {
  auto ed = fixture().session(true);
  int i = 0;
  for (auto _ : state) {
    ed->set_cell(500, 1, std::to_string(170 + (i++ % 20)));
    ed->wait_for_simulation(60s);
    std::optional<SimResult> r = ed->take_result();
    state.counters["views_ms"] = r ? r->views_ms : 0;
  }
}
BENCHMARK(BM_EditToFullTrajectoryWithViews)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

// From the edit to the coarse trajectory with its views' data.
void BM_EditToFirstTrajectoryWithViews(benchmark::State& state) {
  auto ed = fixture().session(true);
  int i = 0;
  for (auto _ : state) {
    ed->set_cell(500, 1, std::to_string(170 + (i++ % 20)));
    std::optional<SimResult> r;
    while (!(r = ed->take_result())) std::this_thread::sleep_for(100us);
    state.counters["views_ms"] = r->views_ms;
    state.PauseTiming();
    ed->wait_for_simulation(60s);
    ed->take_result();
    state.ResumeTiming();
  }
}
BENCHMARK(BM_EditToFirstTrajectoryWithViews)->Unit(benchmark::kMillisecond)->UseRealTime();

// Swapping a full trajectory into the replay (and dropping the one it replaces) on the UI thread.
void BM_AdoptFullTrajectory(benchmark::State& state) {
  auto ed = fixture().session();
  std::optional<FlightSession> session;
  ReplayClock clock;
  int i = 0;
  for (auto _ : state) {
    state.PauseTiming();
    ed->set_cell(500, 1, std::to_string(170 + (i++ % 20)));
    ed->wait_for_simulation(60s);
    std::optional<SimResult> r = ed->take_result();
    state.ResumeTiming();
    adopt_result(std::move(*r), session, clock, "big.csv");
  }
}
BENCHMARK(BM_AdoptFullTrajectory)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace

BENCHMARK_MAIN();
