// TableDocument::validate: the CLI's reader run on the text that would be saved, each of
// its messages then placed on the header, a row or a cell by its line and column.
#include <algorithm>
#include <climits>
#include <utility>

#include "gyropanel/document/table_layout.hpp"
#include "gyropanel/model/csv.hpp"
#include "gyropanel/model/table_reader.hpp"

namespace gyropanel {
namespace {

bool before_or_at(csv::Position a, csv::Position b) {
  return a.line < b.line || (a.line == b.line && a.column <= b.column);
}

struct PlacedRecord {
  csv::Position begin, end;
  std::vector<csv::Position> fields;
};

// The reader skips a row whose cells are all empty and unquoted, like a blank line.
bool written_empty(const TableRecord& r) {
  if (r.cells.size() < 2) return false;  // a lone empty cell is written as ""
  return std::all_of(r.cells.begin(), r.cells.end(), [](const Cell& c) {
    const std::string w = c.raw.empty() ? csv::escape_field(c.text) : c.raw;
    return w.find_first_not_of(" \t") == std::string::npos;
  });
}

// Where each record and each of its fields starts in the written text, as line and column.
std::vector<PlacedRecord> placed_records(const std::string& text, const std::vector<RecordSpan>& spans) {
  std::vector<std::size_t> offsets;
  for (const RecordSpan& s : spans) {
    offsets.push_back(s.begin);
    offsets.insert(offsets.end(), s.field_starts.begin(), s.field_starts.end());
    offsets.push_back(s.end);
  }
  const std::vector<csv::Position> at = csv::positions_of(text, offsets);
  std::vector<PlacedRecord> placed(spans.size());
  std::size_t k = 0;
  for (std::size_t r = 0; r < spans.size(); ++r) {
    placed[r].begin = at[k++];
    for (std::size_t f = 0; f < spans[r].field_starts.size(); ++f) placed[r].fields.push_back(at[k++]);
    placed[r].end = at[k++];
  }
  return placed;
}

// A message put on the header, a row or a cell: the last record starting at or before its
// position (by line alone for a whole-row message), if the position is inside that record.
CellDiagnostic place_diagnostic(Diagnostic d, const std::vector<PlacedRecord>& placed, const TableDocument& document) {
  CellDiagnostic out;
  if (d.line > 0) {
    const csv::Position p{d.line, d.column > 0 ? d.column : 1};
    const auto it = std::upper_bound(placed.begin(), placed.end(), p, [&](csv::Position q, const PlacedRecord& r) {
      return d.column > 0 ? !before_or_at(r.begin, q) : q.line < r.begin.line;
    });
    if (it != placed.begin()) {
      const PlacedRecord& rec = *(it - 1);
      const std::size_t index = std::size_t(it - 1 - placed.begin());
      const bool inside = d.column > 0 ? before_or_at(p, rec.end) : p.line <= rec.end.line;
      if (inside) {
        out.place = index == 0 ? ProblemPlace::Header : ProblemPlace::Row;
        if (index > 0) {
          out.row = index - 1;
          out.row_id = document.row_id(out.row);
        }
        if (d.column > 0) {
          std::size_t field = 0;
          while (field + 1 < rec.fields.size() && before_or_at(rec.fields[field + 1], p)) ++field;
          out.column = field;
        }
      }
    }
  }
  out.diagnostic = std::move(d);
  return out;
}

// The editor's own messages merged into the reader's by line; the reader's closing "too many
// errors" (line 0) stays last.
std::vector<CellDiagnostic> merged_by_line(std::vector<CellDiagnostic> reader, std::vector<CellDiagnostic> editor) {
  if (editor.empty()) return reader;
  std::vector<CellDiagnostic> out;
  std::size_t e = 0;
  int last_line = 0;
  for (CellDiagnostic& d : reader) {
    const int line = d.diagnostic.line == 0 && last_line > 0 ? INT_MAX : d.diagnostic.line;
    last_line = std::max(last_line, d.diagnostic.line);
    while (e < editor.size() && editor[e].diagnostic.line < line) out.push_back(std::move(editor[e++]));
    out.push_back(std::move(d));
  }
  while (e < editor.size()) out.push_back(std::move(editor[e++]));
  return out;
}

}  // namespace

const Validation& TableDocument::validate() const {
  if (validated_revision_ == revision_) return validation_;
  std::vector<RecordSpan> spans;
  const std::string text = DocumentLayout::write(*this, &spans);
  TableReadResult result = read_table_text(text, display_name());
  const std::vector<PlacedRecord> placed = placed_records(text, spans);

  std::vector<CellDiagnostic> reader;
  for (Diagnostic& d : result.diagnostics) reader.push_back(place_diagnostic(std::move(d), placed, *this));
  // Not a reader message: the reader says nothing about a row it skips, so the editor does.
  std::vector<CellDiagnostic> editor;
  for (std::size_t r = 0; r < rows_.size(); ++r)
    if (written_empty(rows_[r]))
      editor.push_back(
          place_diagnostic({display_name(), placed[r + 1].begin.line, 0, Severity::Warning,
                            "the row is empty, so it is skipped like a blank line; fill it in or delete it"},
                           placed, *this));
  Validation v;
  v.diagnostics = merged_by_line(std::move(reader), std::move(editor));
  v.ok = result.plan.has_value();
  if (v.ok) last_valid_plan_ = std::move(result.plan);
  validation_ = std::move(v);
  validated_revision_ = revision_;
  return validation_;
}

const std::optional<FlightPlan>& TableDocument::last_valid_plan() const {
  validate();
  return last_valid_plan_;
}

}  // namespace gyropanel
