// The editor's per-edit cost on a 1000-maneuver table: one cell edit plus validation (the
// same reader the CLI uses), which the app does on every keystroke.
#include <string>

#include <benchmark/benchmark.h>

#include "gyropanel/document/table_document.hpp"

namespace {

void BM_EditAndValidate1000Rows(benchmark::State& state) {
  std::string text = "maneuver,v_hor_kmh,v_vert_kmh,heading_deg,duration_min,note\n0,0,0,0,0,start\n";
  for (int i = 1; i < 1000; ++i) text += std::to_string(i) + ",180,0," + std::to_string(i * 3) + ",0.5,turn\n";
  gyropanel::TableDocument doc = gyropanel::TableDocument::from_text(text);
  int i = 0;
  for (auto _ : state) {
    doc.set_cell(500, 1, std::to_string(170 + (i++ % 20)));
    benchmark::DoNotOptimize(doc.validate().ok);
  }
}
BENCHMARK(BM_EditAndValidate1000Rows)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
