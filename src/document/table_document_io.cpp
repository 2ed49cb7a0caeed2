// TableDocument <-> bytes. Loading uses csv::parse for the meaning of every field, then
// finds each field's exact bytes in the text, so that writing back what was not edited
// reproduces the file byte for byte; everything between records (line breaks, blank and
// comment lines, all-empty rows) is kept verbatim as the next record's "leading" text.
#include <algorithm>
#include <optional>
#include <utility>

#include "gyropanel/document/table_layout.hpp"
#include "gyropanel/model/csv.hpp"
#include "gyropanel/model/table_writer.hpp"
#include "gyropanel/model/text_util.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel {
namespace {

// Byte offsets of the line starts, counted the way csv::parse counts (LF, CR LF, lone CR).
std::vector<std::size_t> line_starts(std::string_view text, std::size_t from) {
  std::vector<std::size_t> starts{0, from};  // index 0 unused: lines are 1-based
  for (std::size_t i = from; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n' || (c == '\r' && (i + 1 >= text.size() || text[i + 1] != '\n'))) starts.push_back(i + 1);
  }
  return starts;
}

// The byte at (line, column), columns counting code points. Positions are asked for in
// text order, so the walk goes on from the last one: linear even for one very long line.
class OffsetCursor {
 public:
  OffsetCursor(std::string_view text, const std::vector<std::size_t>& starts) : text_(text), starts_(starts) {}
  std::size_t seek(csv::Position p) {
    if (p.line <= 0 || std::size_t(p.line) >= starts_.size()) return text_.size();
    if (p.line != line_ || p.column < column_) {
      line_ = p.line;
      column_ = 1;
      offset_ = starts_[std::size_t(p.line)];
    }
    for (; column_ < p.column && offset_ < text_.size(); ++column_) {
      ++offset_;
      while (offset_ < text_.size() && is_continuation(text_[offset_])) ++offset_;
    }
    return offset_;
  }

 private:
  std::string_view text_;
  const std::vector<std::size_t>& starts_;
  int line_ = 0, column_ = 1;
  std::size_t offset_ = 0;
};

// End of the last field of a record: the parser reads it up to a line break (a comma
// would have started another field); a quoted field first up to its closing quote.
std::size_t last_field_end(std::string_view text, std::size_t start, bool quoted) {
  std::size_t i = start;
  if (quoted) {
    std::size_t q = start + 1;
    bool closed = false;
    while (q < text.size()) {
      if (text[q] == '"') {
        if (q + 1 < text.size() && text[q + 1] == '"') {
          q += 2;
          continue;
        }
        closed = true;
        break;
      }
      ++q;
    }
    // Unterminated: the parser re-reads it as unquoted from just after the quote.
    i = closed ? q + 1 : start + 1;
  }
  while (i < text.size() && !is_break(text[i])) ++i;
  return i;
}

std::string_view break_at(std::string_view text, std::size_t i) {
  if (i >= text.size()) return {};
  if (text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n') return text.substr(i, 2);
  return is_break(text[i]) ? text.substr(i, 1) : std::string_view{};
}

// Spreadsheets export empty rows as ",,,,"; the reader skips them like blank lines.
bool is_empty_row(const csv::Record& r) {
  return std::all_of(r.fields.begin(), r.fields.end(),
                     [](const csv::Field& f) { return !f.quoted && trim(f.text).empty(); });
}

// How a cell is written: its bytes from the file, or escaped; the first cell of a record
// must not turn the line into a comment or a blank line (a column was removed before it).
std::string written_cell(const Cell& cell, bool first, bool alone) {
  std::string out = cell.raw.empty() ? csv::escape_field(cell.text) : cell.raw;
  const std::string_view t = trim(out);
  if ((first && t.starts_with('#')) || (alone && t.empty())) {
    out = csv::escape_field(cell.text);
    if (cell.text.empty() || !out.starts_with('"')) out = '"' + out + '"';
  }
  return out;
}

// Where each field of a record starting at byte `begin` lies in the text, [raw_begin, raw_end)
// per field; nothing when the fields do not line up with the text.
struct RecordBytes {
  std::vector<std::size_t> raw_begin, raw_end;
};

std::optional<RecordBytes> record_bytes(std::string_view text, const csv::Record& rec, std::size_t begin,
                                        OffsetCursor& at) {
  // Field i spans from just after comma i-1 to comma i; a quoted field's start is its
  // quote, after the blanks the parser skipped, so its comma is found by skipping back.
  const std::size_t n = rec.fields.size();
  std::vector<std::size_t> field_start(n);
  RecordBytes b{std::vector<std::size_t>(n), std::vector<std::size_t>(n)};
  for (std::size_t i = 0; i < n; ++i) field_start[i] = at.seek(rec.fields[i].start);
  b.raw_begin[0] = begin;
  for (std::size_t i = 1; i < n; ++i) {
    std::size_t p = field_start[i];
    if (p == 0 || p > text.size()) return std::nullopt;
    --p;
    if (rec.fields[i].quoted)
      while (p > begin && is_blank(text[p])) --p;
    if (text[p] != ',') return std::nullopt;
    b.raw_end[i - 1] = p;
    b.raw_begin[i] = p + 1;
  }
  b.raw_end[n - 1] = last_field_end(text, std::max(field_start[n - 1], b.raw_begin[n - 1]), rec.fields[n - 1].quoted);
  return b;
}

// A new flight, valid as it is: take-off, climb to 250 m, level off, a standard-rate quarter
// turn. Written by the table writer, so its header is the one every written table has.
FlightPlan template_plan() {
  const auto row = [](double v_hor_kmh, double v_vert_kmh, double heading_deg, double duration_min, const char* note) {
    Maneuver m;
    m.v_hor_mps = units::kmh_to_mps(v_hor_kmh);
    m.v_vert_mps = units::kmh_to_mps(v_vert_kmh);
    m.heading_deg = heading_deg;
    m.duration_s = duration_min * units::kSecondsPerMinute;
    m.note = note;
    return m;
  };
  FlightPlan plan;
  plan.maneuvers = {row(0, 0, 0, 0, "Lined up on the runway"), row(120, 0, 0, 0.5, "Take-off roll"),
                    row(180, 12, 0, 1.5, "Climb"), row(180, 0, 0, 1, "Level off"),
                    row(180, 0, 90, 0.5, "Standard-rate turn right to heading 090")};
  return plan;
}

}  // namespace

TableDocument DocumentLayout::load(std::string_view text, std::string file_path) {
  TableDocument doc;
  doc.file_path_ = std::move(file_path);
  std::size_t cursor = 0;
  if (text.starts_with(kUtf8Bom)) {
    doc.has_bom_ = true;
    cursor = kUtf8Bom.size();
  }
  const csv::Document parsed = csv::parse(text);
  doc.crlf_ = parsed.crlf;
  const std::vector<std::size_t> starts = line_starts(text, cursor);
  OffsetCursor at(text, starts);

  std::string pending;  // text waiting to become the next record's leading
  bool layout_ok = true;
  for (std::size_t k = 0; k < parsed.records.size() && layout_ok; ++k) {
    const csv::Record& rec = parsed.records[k];
    const std::size_t begin = at.seek({rec.line, 1});
    if (begin < cursor) {
      layout_ok = false;
      break;
    }
    const std::optional<RecordBytes> bytes = record_bytes(text, rec, begin, at);
    if (!bytes) {
      layout_ok = false;
      break;
    }
    const std::size_t n = rec.fields.size();
    const std::vector<std::size_t>& raw_begin = bytes->raw_begin;
    const std::vector<std::size_t>& raw_end = bytes->raw_end;
    const std::size_t end = raw_end[n - 1];
    const std::string_view terminator = break_at(text, end);

    TableRecord record;
    record.cells.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      Cell cell{rec.fields[i].text, std::string(text.substr(raw_begin[i], raw_end[i] - raw_begin[i]))};
      if (cell.raw == csv::escape_field(cell.text)) cell.raw.clear();
      record.cells.push_back(std::move(cell));
    }
    record.terminator = std::string(terminator);
    const std::string_view gap = text.substr(cursor, begin - cursor);
    cursor = end + terminator.size();

    if (k > 0 && is_empty_row(rec)) {  // kept as text, like a blank line
      pending.append(gap);
      pending.append(text.substr(begin, cursor - begin));
      continue;
    }
    record.leading = std::move(pending);
    record.leading.append(gap);
    pending.clear();
    if (k == 0) {
      record.id = doc.next_id();
      doc.header_ = std::move(record);
      doc.has_header_ = true;
    } else {
      record.id = doc.next_id();
      doc.rows_.push_back(std::move(record));
    }
  }
  if (layout_ok) {
    const TableRecord* last = doc.rows_.empty() ? (doc.has_header_ ? &doc.header_ : nullptr) : &doc.rows_.back();
    doc.trailing_newline_ = !last || !last->terminator.empty();
    doc.trailer_ = std::move(pending);
    doc.trailer_.append(text.substr(std::min(cursor, text.size())));
  }
  // A safety net that the round-trip tests keep unused: should the fields not line up with
  // the text, keep the bytes whole rather than write back a damaged table.
  if (!layout_ok || write(doc, nullptr) != text) {
    TableDocument verbatim;
    verbatim.file_path_ = doc.file_path_;
    verbatim.crlf_ = doc.crlf_;
    verbatim.has_bom_ = doc.has_bom_;
    verbatim.trailer_ = std::string(text.substr(doc.has_bom_ ? kUtf8Bom.size() : 0));
    return verbatim;
  }
  return doc;
}

std::string DocumentLayout::write(const TableDocument& doc, std::vector<RecordSpan>* spans) {
  std::string out;
  if (doc.has_bom_) out.append(kUtf8Bom);
  const std::string_view eol = doc.crlf_ ? "\r\n" : "\n";
  const auto emit = [&](const TableRecord& r, bool last) {
    out += r.leading;
    RecordSpan span;
    span.begin = out.size();
    const std::size_t n = r.cells.size();
    if (n == 0) {
      span.field_starts.push_back(out.size());
      out += "\"\"";  // a record needs a field; an empty line would not be one
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (i > 0) out += ',';
      const std::string w = written_cell(r.cells[i], i == 0, n == 1);
      const std::size_t lead = w.find_first_not_of(" \t");
      const bool quoted = lead != std::string::npos && w[lead] == '"';
      span.field_starts.push_back(out.size() + (quoted ? lead : 0));
      out += w;
    }
    span.end = out.size();
    if (!last || doc.trailing_newline_ || !doc.trailer_.empty())
      out += r.terminator.empty() ? eol : std::string_view(r.terminator);
    if (spans) spans->push_back(std::move(span));
  };
  if (doc.has_header_) {
    emit(doc.header_, doc.rows_.empty());
    for (std::size_t i = 0; i < doc.rows_.size(); ++i) emit(doc.rows_[i], i + 1 == doc.rows_.size());
  }
  out += doc.trailer_;
  return out;
}

TableDocument TableDocument::from_text(std::string_view text, std::string file_path) {
  return DocumentLayout::load(text, std::move(file_path));
}

std::string TableDocument::serialize() const { return DocumentLayout::write(*this, nullptr); }

TableDocument TableDocument::new_from_template() {
  const std::vector<std::string> comments = {
      "A new flight. Row 0 is where the aircraft starts (duration 0); each later row is",
      "reached smoothly from the one before, over duration_min minutes."};
  return from_text(format_table_text(template_plan(), comments));
}

}  // namespace gyropanel
