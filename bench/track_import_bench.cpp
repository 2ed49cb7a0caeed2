// gyropanel import on 100 000 fixes: flight 1 flown by the exact scheme and sampled every
// 27.7 ms as GPX (with 3 m of noise on a second copy), then read, cleaned and fitted.
// Run: build/bench/track_import_bench  (docs/interop.md has the figures and the whole command's)
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include <benchmark/benchmark.h>

#include "gyropanel/interop/local_frame.hpp"
#include "gyropanel/interop/track.hpp"
#include "gyropanel/interop/track_fit.hpp"
#include "gyropanel/model/embedded.hpp"
#include "gyropanel/model/segment.hpp"
#include "gyropanel/model/table_reader.hpp"

namespace {

using namespace gyropanel;
using namespace gyropanel::interop;

constexpr int kFixes = 100'000;

// Flight 1's exact path as GPX text with kFixes track points, `noise_m` of GPS noise.
std::string flight1_gpx(double noise_m) {
  const FlightPlan plan = *read_table_text(*embedded_file("flights/flight1.csv"), "flight1.csv").plan;
  const auto segments = segments_of(plan);
  const double every_s = plan.total_duration_s() / (kFixes - 1);
  const LocalFrame frame(47.26, 11.35);
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0.0, noise_m);
  std::string gpx = "<?xml version=\"1.0\"?>\n<gpx version=\"1.1\"><trk><trkseg>\n";
  std::size_t n = 0;
  double start_s = 0;
  Vec3 at_m;  // where maneuver n starts
  for (int i = 0; i < kFixes; ++i) {
    const double t = i * every_s;
    while (n + 1 < segments.size() && t > start_s + segments[n].duration_s) {
      at_m += integrate_exact(segments[n]).displacement_m;
      start_s += segments[n].duration_s;
      ++n;
    }
    const double tau = std::min(t - start_s, segments[n].duration_s);
    const Vec3 d = tau > 0 ? integrate_exact(sub_segment(segments[n], 0, tau)).displacement_m : Vec3{};
    const GeoPoint g = frame.to_geo(at_m.x + d.x + noise(rng), at_m.y + d.y + noise(rng));
    const long long ms = 1'700'000'000'000LL + std::llround(t * 1000);
    char line[256];
    std::snprintf(line, sizeof line, "<trkpt lat=\"%.9f\" lon=\"%.9f\"><ele>%.2f</ele><time>%s</time></trkpt>\n",
                  g.lat_deg, g.lon_deg, 600 + at_m.z + d.z + 0.5 * noise(rng), format_utc_iso(ms).c_str());
    gpx += line;
  }
  return gpx + "</trkseg></trk></gpx>\n";
}

void read_gpx_100k(benchmark::State& state) {
  const std::string gpx = flight1_gpx(0.0);
  for (auto _ : state) benchmark::DoNotOptimize(read_track_text(gpx, TrackFormat::Gpx, "b.gpx").fixes.size());
  state.SetItemsProcessed(state.iterations() * kFixes);
}

void fit_100k(benchmark::State& state) {
  const std::string gpx = flight1_gpx(double(state.range(0)));
  const std::vector<Fix> fixes = clean_track(read_track_text(gpx, TrackFormat::Gpx, "b.gpx").fixes).fixes;
  int maneuvers = 0;
  for (auto _ : state) maneuvers = fit_track(fixes, FitTolerance{}).plan.maneuver_count();
  state.counters["maneuvers"] = maneuvers;
  state.SetItemsProcessed(state.iterations() * kFixes);
}

}  // namespace

BENCHMARK(read_gpx_100k)->Unit(benchmark::kMillisecond);
BENCHMARK(fit_100k)->Arg(0)->Arg(3)->ArgName("noise_m")->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
