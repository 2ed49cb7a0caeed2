// The plotting component against a 10-million-sample trace: the min/max pyramid is built once
// (timed on its own), then every frame decimates per pixel column and draws into an
// ImDrawList 1280 pixels wide. The goal is well under 16 ms a frame (60 fps).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>

#include "gyropanel/views/plot.hpp"
#include "support/draw_probe.hpp"

namespace {

using namespace gyropanel::views;

constexpr std::size_t kSamples = 10'000'000;

// A random walk with spikes, like a long trace with a few events in it.
std::vector<double> trace(std::size_t n) {
  std::mt19937 rng(1);
  std::normal_distribution<double> step(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> y(n);
  double v = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    v += step(rng);
    y[i] = v + (u(rng) < 1e-5 ? 1e4 : 0.0);
  }
  return y;
}

std::shared_ptr<const std::vector<double>> times(std::size_t n) {
  auto x = std::make_shared<std::vector<double>>(n);
  for (std::size_t i = 0; i < n; ++i) (*x)[i] = double(i) * 1e-3;  // seconds
  return x;
}

// Built once for all benchmarks (outside every timed loop).
struct Data {
  std::shared_ptr<const std::vector<double>> x = times(kSamples);
  SampledSeries a{x, trace(kSamples)}, b{x, trace(kSamples)}, c{x, trace(kSamples)};
};
const Data& data() {
  static const Data d;
  return d;
}

testing::ImGuiHarness& imgui() {
  static testing::ImGuiHarness h(ImVec2(1280, 720));
  return h;
}

PlotSpec spec_of(std::initializer_list<const SampledSeries*> series) {
  PlotSpec spec;
  spec.title = "10 million samples";
  spec.x = AxisSpec::of("t", "s");
  spec.y = AxisSpec::of("value", "");
  const ImU32 colours[] = {colour::kNorth, colour::kEast, colour::kUp};
  int i = 0;
  for (const SampledSeries* s : series) {
    std::string name = "trace ";
    name += std::to_string(i + 1);
    spec.series.push_back({name, s, colours[i++ % 3]});
  }
  spec.cursor_x = 4000.0;
  return spec;
}

void BM_BuildPyramid10M(benchmark::State& state) {
  const auto y = trace(kSamples);
  for (auto _ : state) {
    MinMaxPyramid p(y);
    benchmark::DoNotOptimize(p);
  }
  state.counters["samples"] = double(kSamples);
  state.counters["pyramid_MB"] = double(MinMaxPyramid(y).memory_bytes()) / 1e6;
}
BENCHMARK(BM_BuildPyramid10M)->Unit(benchmark::kMillisecond);

void BM_Decimate10M(benchmark::State& state) {
  const Data& d = data();
  const AxisMap map(0.0, d.x->back(), 0.0, 1280.0);
  const auto bounds = column_bounds(map, 0.0, 1280);
  std::vector<Column> cols;
  for (auto _ : state) {
    decimate(d.a, bounds, cols);
    benchmark::DoNotOptimize(cols.data());
  }
}
BENCHMARK(BM_Decimate10M)->Unit(benchmark::kMicrosecond);

// One frame: a fresh draw list, the whole plot (axes, ticks, grid, series, cursor, legend).
void draw_frames(benchmark::State& state, const PlotSpec& spec) {
  auto& h = imgui();
  std::size_t vertices = 0;
  for (auto _ : state) {
    ImDrawList* dl = h.fresh_list();
    draw_plot(dl, ImVec2(0, 0), ImVec2(1280, 720), spec, ViewStyle{});
    vertices = std::size_t(dl->VtxBuffer.Size);
    benchmark::DoNotOptimize(dl->VtxBuffer.Data);
  }
  state.counters["vertices"] = double(vertices);
  state.counters["fps"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_DrawPlot10M_1280px(benchmark::State& state) { draw_frames(state, spec_of({&data().a})); }
BENCHMARK(BM_DrawPlot10M_1280px)->Unit(benchmark::kMillisecond);

void BM_DrawPlot3x10M_1280px(benchmark::State& state) {
  draw_frames(state, spec_of({&data().a, &data().b, &data().c}));
}
BENCHMARK(BM_DrawPlot3x10M_1280px)->Unit(benchmark::kMillisecond);

void BM_DrawPlot10M_Zoomed1Percent(benchmark::State& state) {
  PlotSpec spec = spec_of({&data().a});
  spec.x.range = Range{5000.0, 5100.0};  // 100 000 of the 10 million samples
  draw_frames(state, spec);
}
BENCHMARK(BM_DrawPlot10M_Zoomed1Percent)->Unit(benchmark::kMillisecond);

// For comparison: every sample of a 1-million-sample trace through AddPolyline, no decimation.
void BM_NaivePolyline1M(benchmark::State& state) {
  auto& h = imgui();
  const Data& d = data();
  const std::size_t n = 1'000'000;
  const AxisMap mx(0.0, (*d.x)[n - 1], 0.0, 1280.0);
  const MinMax r = d.a.y_range(0, n);
  const AxisMap my(r.min, r.max, 720.0, 0.0);
  std::vector<ImVec2> pts(n);
  for (auto _ : state) {
    ImDrawList* dl = h.fresh_list();
    for (std::size_t i = 0; i < n; ++i) pts[i] = ImVec2(mx.px((*d.x)[i]), my.px(d.a.y()[i]));
    draw_polyline(dl, pts.data(), int(n), colour::kNorth, 1.5f);
    benchmark::DoNotOptimize(dl->VtxBuffer.Data);
  }
}
BENCHMARK(BM_NaivePolyline1M)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
