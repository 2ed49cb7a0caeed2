// gyropanel import on 100 000 fixes. The tracks: flight 1 flown by the exact scheme and sampled
// every 27.7 ms as GPX (with 3 m of noise on a second copy), and a glider's thermalling flight
// of 2 h 34 min in a wind from 250° at 12 kt (aero-tow, then 25 thermals of six 18 s circles
// each with a glide between, drifting with the wind as the model flies it), sampled every 92 ms.
// The parts (read, cleaned and fitted), and the whole import as the command does it
// (`import_track` with the default tolerance and --wind auto: the wind estimate from circling,
// the fit in that wind, the table written and read back, the deviations).
// Run: build/bench/track_import_bench  (docs/interop.md has the figures and the whole command's);
// build/bench/track_import_bench --write_tracks=DIR writes the tracks, for timing the command.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <benchmark/benchmark.h>

#include "gyropanel/interop/local_frame.hpp"
#include "gyropanel/interop/track.hpp"
#include "gyropanel/interop/track_fit.hpp"
#include "gyropanel/interop/track_import.hpp"
#include "gyropanel/interop/track_wind.hpp"
#include "gyropanel/model/embedded.hpp"
#include "gyropanel/model/segment.hpp"
#include "gyropanel/model/table_reader.hpp"

namespace {

using namespace gyropanel;
using namespace gyropanel::interop;

constexpr int kFixes = 100'000;

enum Flight { kFlight1 = 1, kThermals = 2 };

// A glider's flight as a table: aero-tow to 630 m, then 25 times a thermal (a 6 s entry, six
// circles at 20°/s and 90 km/h climbing 2 m/s, left and right in turn, a 6 s roll-out) and a
// glide of 4 min at 110 km/h sinking 0.9 m/s onto a new heading. Flown in a wind from 250° at 12 kt.
FlightPlan thermals_plan() {
  std::string text = "#! wind = 250@12\nmaneuver,v_hor_kmh,v_vert_kmh,heading_deg,duration_min\n";
  text += "0,0,0,240,0\n1,110,0,240,0.5\n2,120,10.8,240,3.5\n";
  double heading_deg = 240;
  int row = 3;
  const auto add = [&](double v_kmh, double v_vert_kmh, double turn_deg, double minutes) {
    heading_deg += turn_deg;
    char line[128];
    std::snprintf(line, sizeof line, "%d,%g,%g,%g,%g\n", row++, v_kmh, v_vert_kmh, heading_deg, minutes);
    text += line;
  };
  for (int k = 0; k < 25; ++k) {
    const double side = k % 2 ? -1 : 1;
    add(90, 7.2, side * 120, 0.1);
    add(90, 7.2, side * 6 * 360, 1.8);
    add(110, -3.24, side * 60, 0.1);
    add(110, -3.24, (k % 3 - 1) * 40.0, 4);
  }
  return *read_table_text(text, "thermals.csv").plan;
}

FlightPlan flight_plan(Flight flight) {
  if (flight == kThermals) return thermals_plan();
  return *read_table_text(*embedded_file("flights/flight1.csv"), "flight1.csv").plan;
}

// The plan's path as GPX text with kFixes track points, `noise_m` of GPS noise: the air path
// by the exact scheme, carried by the table's wind while airborne (air_times_s, the model's rule).
std::string gpx_of(const FlightPlan& plan, double noise_m) {
  const auto segments = segments_of(plan);
  const double every_s = plan.total_duration_s() / (kFixes - 1);
  std::vector<double> times_s;
  for (int i = 0; i < kFixes; ++i) times_s.push_back(i * every_s);
  const std::vector<double> air_s = air_times_s(plan, times_s);
  const auto& winds = plan.settings.environment.wind;
  const WindVector w = winds.empty() ? WindVector{} : wind_vector(winds.front());
  const LocalFrame frame(47.26, 11.35);
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0.0, noise_m);
  std::string gpx = "<?xml version=\"1.0\"?>\n<gpx version=\"1.1\"><trk><trkseg>\n";
  std::size_t n = 0;
  double start_s = 0;
  Vec3 at_m;  // where maneuver n starts
  for (int i = 0; i < kFixes; ++i) {
    const double t = times_s[i];
    while (n + 1 < segments.size() && t > start_s + segments[n].duration_s) {
      at_m += integrate_exact(segments[n]).displacement_m;
      start_s += segments[n].duration_s;
      ++n;
    }
    const double tau = std::min(t - start_s, segments[n].duration_s);
    Vec3 p = at_m + (tau > 0 ? integrate_exact(sub_segment(segments[n], 0, tau)).displacement_m : Vec3{});
    p.x += w.north_mps * air_s[i] + noise(rng);
    p.y += w.east_mps * air_s[i] + noise(rng);
    const GeoPoint g = frame.to_geo(p.x, p.y);
    const long long ms = 1'700'000'000'000LL + std::llround(t * 1000);
    char line[256];
    std::snprintf(line, sizeof line, "<trkpt lat=\"%.9f\" lon=\"%.9f\"><ele>%.2f</ele><time>%s</time></trkpt>\n",
                  g.lat_deg, g.lon_deg, 600 + p.z + 0.5 * noise(rng), format_utc_iso(ms).c_str());
    gpx += line;
  }
  return gpx + "</trkseg></trk></gpx>\n";
}

std::string flight_gpx(Flight flight, double noise_m) { return gpx_of(flight_plan(flight), noise_m); }

void read_gpx_100k(benchmark::State& state) {
  const std::string gpx = flight_gpx(kFlight1, 0.0);
  for (auto _ : state) benchmark::DoNotOptimize(read_track_text(gpx, TrackFormat::Gpx, "b.gpx").fixes.size());
  state.SetItemsProcessed(state.iterations() * kFixes);
}

void fit_100k(benchmark::State& state) {
  const std::string gpx = flight_gpx(kFlight1, double(state.range(0)));
  const std::vector<Fix> fixes = clean_track(read_track_text(gpx, TrackFormat::Gpx, "b.gpx").fixes).fixes;
  int maneuvers = 0;
  for (auto _ : state) maneuvers = fit_track(fixes, FitTolerance{}).plan.maneuver_count();
  state.counters["maneuvers"] = maneuvers;
  state.SetItemsProcessed(state.iterations() * kFixes);
}

// The whole import of a GPX file, as `gyropanel import big.gpx --out big.csv` does it (all but
// printing the report and the atomic save of the table's text).
void import_100k(benchmark::State& state) {
  const auto flight = Flight(state.range(0));
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() /
      ("gyropanel_import_bench_" + std::to_string(state.range(0)) + "_" + std::to_string(state.range(1)) + ".gpx");
  std::ofstream(path, std::ios::binary) << flight_gpx(flight, double(state.range(1)));
  TrackImport r;
  for (auto _ : state) {
    r = import_track(path.string(), TrackFormat::Gpx, FitTolerance{}, path.filename().string(), "big.csv",
                     "gyropanel import");
    benchmark::DoNotOptimize(r.table_text.size());
  }
  std::filesystem::remove(path);
  if (!r.ok()) state.SkipWithError("the import failed");
  state.counters["maneuvers"] = r.plan.maneuver_count();
  state.counters["wind_kt"] = r.wind.wind ? r.wind.wind->speed_kt : 0.0;
  state.counters["fixes_outside"] = r.deviation.fixes_outside;
  state.SetLabel(r.wind.how);
  state.SetItemsProcessed(state.iterations() * kFixes);
}

// --write_tracks=DIR writes the tracks the import is timed on to DIR, for timing the whole
// command on them: flight1-exact.gpx, flight1-noise3.gpx, thermals-exact.gpx, thermals-noise3.gpx.
int write_tracks(const std::filesystem::path& dir) {
  for (const Flight flight : {kFlight1, kThermals})
    for (const int noise_m : {0, 3}) {
      const std::string name = std::string(flight == kFlight1 ? "flight1" : "thermals") +
                               (noise_m ? "-noise" + std::to_string(noise_m) : std::string("-exact")) + ".gpx";
      std::ofstream out(dir / name, std::ios::binary);
      out << flight_gpx(flight, noise_m);
      if (!out) {
        std::fprintf(stderr, "cannot write %s\n", (dir / name).c_str());
        return 1;
      }
    }
  return 0;
}

}  // namespace

BENCHMARK(read_gpx_100k)->Unit(benchmark::kMillisecond);
BENCHMARK(fit_100k)->Arg(0)->Arg(3)->ArgName("noise_m")->Unit(benchmark::kMillisecond);
BENCHMARK(import_100k)
    ->Args({kFlight1, 0})
    ->Args({kFlight1, 3})
    ->Args({kThermals, 0})
    ->Args({kThermals, 3})
    ->ArgNames({"flight", "noise_m"})
    ->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
  const std::string flag = "--write_tracks=";
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]).rfind(flag, 0) == 0) return write_tracks(argv[i] + flag.size());
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
