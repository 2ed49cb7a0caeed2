// Headless panel frames at 1280x800 through SDL's software renderer: with the dial faces
// cached in textures (the seed's draw-once technique) and with every face redrawn each frame.
// Each benchmark also reports median_ms, the median of the individual frame times.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "gyropanel/model/aircraft_profile.hpp"
#include "gyropanel/render/panel_painter.hpp"
#include "gyropanel/session/flight_session.hpp"

namespace {

using namespace gyropanel;

const session::FlightSession& session() {
  static const session::FlightSession s = [] {
    std::vector<Diagnostic> d;
    auto plan = session::read_flight(session::kBuiltinFlight, &d);
    return *session::make_session(std::move(*plan), default_aircraft_profile(), SimOptions{}, "flight1", nullptr);
  }();
  return s;
}

void panel_frames(benchmark::State& state, bool cached) {
  const int w = 1280, h = 800;
  render::OffscreenRenderer r(w, h);
  r.painter().cache().enabled = cached;
  const auto& s = session();
  const auto layout = gauges::layout_panel(ImVec2(0, 0), ImVec2(float(w), float(h)), int(s.profile().tanks.size()));
  r.render(layout, gauges::panel_data_at(*s.trajectory, 0.0), gauges::UnitSystem::Aviation,
           &s.profile());  // faces, fonts
  std::vector<double> ms;
  double t = 0.0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    r.render(layout, gauges::panel_data_at(*s.trajectory, t), gauges::UnitSystem::Aviation, &s.profile());
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    t = std::fmod(t + 7.3, s.duration_s());
  }
  std::nth_element(ms.begin(), ms.begin() + long(ms.size() / 2), ms.end());
  state.counters["median_ms"] = ms.empty() ? 0.0 : ms[ms.size() / 2];
  state.counters["faces_drawn"] = double(r.painter().cache().renders());
}

void BM_PanelFrameCachedFaces(benchmark::State& state) { panel_frames(state, true); }
void BM_PanelFrameRedrawnFaces(benchmark::State& state) { panel_frames(state, false); }

BENCHMARK(BM_PanelFrameCachedFaces)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_PanelFrameRedrawnFaces)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
