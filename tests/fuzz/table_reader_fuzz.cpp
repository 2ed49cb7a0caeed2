// libFuzzer entry: any bytes must give a bounded, consistent result without a crash, and
// what the tokenizer reads must survive being written back with escape_field.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "gyropanel/model/csv.hpp"
#include "gyropanel/model/table_reader.hpp"

namespace {

using namespace gyropanel;

void require(bool ok) {
  if (!ok) std::abort();  // libFuzzer saves the input that got here
}

void check_reader(std::string_view text) {
  const TableReadResult r = read_table_text(text, "fuzz.csv");
  require(r.plan.has_value() == !has_errors(r.diagnostics));
  require(r.diagnostics.size() <= std::size_t(kMaxDiagnostics) + 1);
  for (const Diagnostic& d : r.diagnostics) {
    require(d.line >= 0 && d.column >= 0 && !d.message.empty());
    require(!format_diagnostic(d).empty());
  }
  if (!r.plan) return;
  const auto& ms = r.plan->maneuvers;
  require(ms.size() >= 2 && ms[0].duration_s == 0.0);
  for (std::size_t i = 0; i < ms.size(); ++i) {
    const Maneuver& m = ms[i];
    require(std::isfinite(m.v_hor_mps) && m.v_hor_mps >= 0 && std::isfinite(m.v_vert_mps));
    require(std::isfinite(m.heading_deg) && std::isfinite(m.duration_s));
    require(i == 0 || m.duration_s > 0);
    require(!m.pitch_deg || (*m.pitch_deg >= -90 && *m.pitch_deg <= 90));
    require(!m.roll_deg || std::isfinite(*m.roll_deg));
    require(m.source_line >= 1);
  }
}

void check_round_trip(std::string_view text) {
  const csv::Document doc = csv::parse(text);
  require(doc.problem_count >= int(doc.problems.size()));
  if (doc.problem_count > 0) return;
  std::string written;
  for (const csv::Record& record : doc.records) {
    require(!record.fields.empty());
    if (record.fields.size() == 1 && record.fields[0].text.empty()) {
      written += "\"\"\n";  // an empty line would be a blank line
      continue;
    }
    for (std::size_t i = 0; i < record.fields.size(); ++i) {
      if (i > 0) written += ',';
      written += csv::escape_field(record.fields[i].text);
    }
    written += '\n';
  }
  const csv::Document again = csv::parse(written);
  require(again.problem_count == 0 && again.comments.empty());
  require(again.records.size() == doc.records.size());
  for (std::size_t r = 0; r < doc.records.size(); ++r) {
    const auto& a = doc.records[r].fields;
    const auto& b = again.records[r].fields;
    require(a.size() == b.size());
    for (std::size_t f = 0; f < a.size(); ++f) require(a[f].text == b[f].text);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  check_reader(text);
  check_round_trip(text);
  return 0;
}
