// Maneuver table (flights/*.csv) -> FlightPlan. The contract is docs/file-format.md; the
// CSV syntax itself is csv.cpp's job. Every problem is collected, none thrown.
#include "gyropanel/model/table_reader.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

#include "gyropanel/model/column_suggestions.hpp"
#include "gyropanel/model/csv.hpp"
#include "gyropanel/model/flight_settings.hpp"
#include "gyropanel/model/table_columns.hpp"
#include "gyropanel/model/table_number.hpp"
#include "gyropanel/model/text_util.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel {
namespace {

// The text, number and column helpers are in text_util, table_number and column_suggestions.
using detail::got;
using detail::Number;
using detail::number_error_message;
using detail::NumberError;
using detail::parse_number;
using detail::unknown_column_message;

// The reader's index of each known column; the same order as ColumnKind.
enum Column { kManeuver, kVHor, kVVert, kHeading, kDuration, kRoll, kPitch, kNote, kColumnCount };
static_assert(kColumnCount == kKnownColumns.size());
static_assert(int(ColumnKind::DurationMin) == kDuration && int(ColumnKind::Note) == kNote);

std::string_view column_name(Column c) { return kKnownColumns[c].name; }

// ---------------------------------------------------------------- the reader

std::string format_clock(double t_s) {  // m:ss, minutes not wrapped into hours
  if (!(t_s < 1e9)) return std::to_string(t_s) + " s";
  const long long total = std::llround(t_s);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%lld:%02lld", total / 60, total % 60);
  return buf;
}

std::string format_metres(double z_m) {
  char buf[48];
  std::snprintf(buf, sizeof buf, std::fabs(z_m) < 10.0 ? "%.1f" : "%.0f", z_m);
  return buf;
}

}  // namespace

std::optional<Diagnostic> find_not_text(std::string_view text, const std::string& file_name) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const auto problem = [&](int line, int column, std::string message) {
    return Diagnostic{file_name, line, column, Severity::Error, std::move(message)};
  };
  if (text.size() >= 4 && (text.starts_with(std::string_view("\xFF\xFE\0\0", 4)) ||
                           text.starts_with(std::string_view("\0\0\xFE\xFF", 4)))) {
    return problem(0, 0,
                   "file looks like UTF-32 (byte-order mark " + hex_byte(byte(0)) + " " + hex_byte(byte(1)) + " " +
                       hex_byte(byte(2)) + " " + hex_byte(byte(3)) + "); save it as UTF-8");
  }
  if (text.starts_with("\xFF\xFE") || text.starts_with("\xFE\xFF")) {
    return problem(0, 0,
                   "file looks like UTF-16 (byte-order mark " + hex_byte(byte(0)) + " " + hex_byte(byte(1)) +
                       "); save it as UTF-8");
  }
  const std::size_t nul = text.find('\0');
  if (nul == std::string_view::npos) return std::nullopt;
  // ASCII text in UTF-16 without a byte-order mark: NUL in every other byte.
  const bool le = text.size() >= 4 && byte(0) && !byte(1) && byte(2) && !byte(3);
  const bool be = text.size() >= 4 && !byte(0) && byte(1) && !byte(2) && byte(3);
  if (le || be) return problem(0, 0, "file looks like UTF-16 (every other byte is NUL); save it as UTF-8");
  const csv::Position at = csv::position_of(text, nul);
  return problem(at.line, at.column, "file is binary (NUL byte at line " + std::to_string(at.line) + ")");
}

namespace {

class Reader {
 public:
  Reader(std::string_view text, const std::string& file) : text_(text), file_(file) {}

  TableReadResult run() {
    if (check_encoding()) {
      const csv::Document doc = csv::parse(text_);
      syntax_error_count_ = doc.problem_count;
      // Kept apart from the reader's own findings: each list is in file order, so the first
      // kMaxDiagnostics of their merge are right as long as each keeps that many.
      for (const auto& p : doc.problems) {
        if (syntax_.size() > std::size_t(kMaxDiagnostics)) break;
        syntax_.push_back({file_, p.at.line, p.at.column, Severity::Error, p.message});
      }
      read_table(doc);
    }
    return finish();
  }

 private:
  struct Cell {  // one row's value of a column, when the column exists
    double value = 0.0;
    bool ok = false;
  };

  void add(int line, int column, Severity severity, std::string message) {
    if (severity == Severity::Error) ++error_count_;
    if (diagnostics_.size() > std::size_t(kMaxDiagnostics)) return;  // enough to merge and cut
    diagnostics_.push_back({file_, line, column, severity, std::move(message)});
  }
  void error(int line, int column, std::string message) { add(line, column, Severity::Error, std::move(message)); }
  void error_at(const csv::Field& f, std::string message) { error(f.start.line, f.start.column, std::move(message)); }

  // File-level problems that make the text unreadable as a table; false = stop here.
  bool check_encoding() {
    const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text_[i]); };
    const std::string_view body = text_.starts_with(kUtf8Bom) ? text_.substr(kUtf8Bom.size()) : text_;
    if (body.empty()) {
      error(0, 0, "file is empty");
      return false;
    }
    if (std::optional<Diagnostic> d = find_not_text(text_, file_)) {
      error(d->line, d->column, std::move(d->message));
      return false;
    }
    for (std::size_t i = 0; i < text_.size();) {
      const std::size_t n = utf8_length(text_, i);
      if (n == 0) {
        const csv::Position at = csv::position_of(text_, i);
        error(at.line, at.column,
              "invalid UTF-8 (byte " + hex_byte(byte(i)) +
                  "); save the file as UTF-8 (it may be Latin-1 or Windows-1252)");
        break;  // one is enough: the whole file has the same encoding
      }
      i += n;
    }
    return true;
  }

  void read_table(const csv::Document& doc) {
    if (doc.records.empty()) {
      error(0, 0, "file has no table, only comments and blank lines");
      return;
    }
    const csv::Record& header = doc.records.front();
    read_flight_settings(doc, header.line);
    if (!read_header(header)) return;

    std::vector<const csv::Record*> rows;
    for (std::size_t i = 1; i < doc.records.size(); ++i)
      if (!is_empty_row(doc.records[i])) rows.push_back(&doc.records[i]);
    if (rows.empty()) {
      error(header.line, 0, "the table has a header but no rows");
      return;
    }
    if (rows.size() == 1)
      error(rows[0]->line, 0,
            "the table has only the initial state (row 0); add at least "
            "one maneuver row after it");

    plan_.name = file_;
    plan_.has_roll = index_[kRoll] >= 0;
    plan_.has_pitch = index_[kPitch] >= 0;
    plan_.maneuvers.reserve(rows.size());
    double expected_number = 0;
    for (std::size_t k = 0; k < rows.size(); ++k) read_row(*rows[k], k, expected_number);
  }

  // The `#!` lines above the header (flight_settings.hpp).
  void read_flight_settings(const csv::Document& doc, int header_line) {
    std::vector<Diagnostic> found;
    plan_.settings = read_settings(doc.comments, header_line, file_, found);
    for (Diagnostic& d : found) add(d.line, d.column, d.severity, std::move(d.message));
  }

  // Spreadsheets export empty rows as ",,,,"; they are skipped like blank lines.
  static bool is_empty_row(const csv::Record& r) {
    return std::all_of(r.fields.begin(), r.fields.end(),
                       [](const csv::Field& f) { return !f.quoted && trim(f.text).empty(); });
  }

  // Maps known column names to field indexes; false when no row can be read at all.
  bool read_header(const csv::Record& header) {
    header_size_ = header.fields.size();
    index_.fill(-1);
    const bool all_numbers = std::all_of(header.fields.begin(), header.fields.end(), [](const csv::Field& f) {
      return parse_number(f.text).error == NumberError::None;
    });
    if (all_numbers) {
      error(header.line, 1,
            "the first row must be the header naming the columns (e.g. "
            "maneuver,v_hor_kmh,v_vert_kmh,heading_deg,duration_min), "
            "got a row of numbers");
      return false;
    }
    for (std::size_t i = 0; i < header.fields.size(); ++i) {
      const csv::Field& f = header.fields[i];
      const std::string_view name = trim(f.text);
      if (name.empty()) {
        error_at(f, "column " + std::to_string(i + 1) + " of the header has no name");
        continue;
      }
      const auto known =
          std::find_if(kKnownColumns.begin(), kKnownColumns.end(), [&](const ColumnInfo& c) { return c.name == name; });
      if (known == kKnownColumns.end()) {
        error_at(f, unknown_column_message(name));
        continue;
      }
      int& slot = index_[std::size_t(known - kKnownColumns.begin())];
      if (slot >= 0) {
        error_at(f, "duplicate column " + quoted(name) + " (first at column " + std::to_string(slot + 1) + ")");
        continue;
      }
      slot = int(i);
    }
    for (std::size_t c = 0; c < kKnownColumns.size(); ++c)
      if (kKnownColumns[c].required && index_[c] < 0)
        error(header.line, 0, "missing required column \"" + std::string(kKnownColumns[c].name) + "\"");
    return true;
  }

  // Parses one numeric cell of column c; reports and returns !ok on any problem.
  Cell number(const csv::Record& row, Column c) {
    if (index_[c] < 0) return {};
    const csv::Field& f = row.fields[std::size_t(index_[c])];
    const Number n = parse_number(f.text);
    if (n.error != NumberError::None) {
      error_at(f, number_error_message(column_name(c), f.text, n.error));
      return {};
    }
    return {n.value, true};
  }

  const csv::Field& field(const csv::Record& row, Column c) const { return row.fields[std::size_t(index_[c])]; }

  void read_row(const csv::Record& row, std::size_t k, double& expected_number) {
    const double expected = expected_number;
    expected_number += 1;
    if (row.fields.size() != header_size_) {
      const std::string message = "row has " + std::to_string(row.fields.size()) +
                                  (row.fields.size() == 1 ? " field" : " fields") + ", header has " +
                                  std::to_string(header_size_);
      if (row.fields.size() > header_size_)
        error_at(row.fields[header_size_], message);
      else
        error(row.line, 0, message);
      return;  // the cells are probably shifted; checking them would only add noise
    }
    const int errors_before = error_count_;

    if (index_[kManeuver] >= 0) {
      const csv::Field& f = field(row, kManeuver);
      const Number n = parse_number(f.text);
      if (n.error != NumberError::None || n.value != expected) {
        error_at(f, "maneuver must be " + std::to_string(static_cast<long long>(expected)) +
                        " (rows are numbered in order), got " + got(f.text));
        // Renumber from here so one gap is one error, not one per later row.
        if (n.error == NumberError::None && n.value == std::floor(n.value) && std::fabs(n.value) < 1e9)
          expected_number = n.value + 1;
      }
    }

    const Cell v_hor = number(row, kVHor);
    if (v_hor.ok && v_hor.value < 0)
      error_at(field(row, kVHor), "v_hor_kmh must be >= 0, got " + got(field(row, kVHor).text));
    const Cell v_vert = number(row, kVVert);
    const Cell heading = number(row, kHeading);
    const Cell duration = number(row, kDuration);
    if (duration.ok) {
      const std::string text = got(field(row, kDuration).text);
      if (k == 0 && duration.value != 0)
        error_at(field(row, kDuration), "the first row is the initial state and must have duration_min 0, got " + text);
      else if (k > 0 && !(duration.value > 0))
        error_at(field(row, kDuration), "duration_min must be > 0, got " + text);
    }
    // A row may leave its roll empty: the maneuvers to and from it are then coordinated.
    const bool roll_empty = index_[kRoll] >= 0 && !field(row, kRoll).quoted && trim(field(row, kRoll).text).empty();
    const Cell roll = roll_empty ? Cell{} : number(row, kRoll);
    const Cell pitch = number(row, kPitch);
    if (pitch.ok && !(pitch.value >= -90 && pitch.value <= 90))
      error_at(field(row, kPitch), "pitch_deg must be between -90 and 90, got " + got(field(row, kPitch).text));

    if (error_count_ != errors_before) return;
    Maneuver m;
    m.v_hor_mps = units::kmh_to_mps(v_hor.value);
    m.v_vert_mps = units::kmh_to_mps(v_vert.value);
    m.heading_deg = heading.value;
    m.duration_s = units::min_to_s(duration.value);
    if (roll.ok) m.roll_deg = roll.value;
    if (pitch.ok) m.pitch_deg = pitch.value;
    if (index_[kNote] >= 0) {
      const csv::Field& f = field(row, kNote);
      m.note = f.quoted ? f.text : std::string(trim(f.text));
    }
    m.source_line = row.line;
    // Finite km/h or minutes can still overflow when converted (e.g. 1e308 min).
    const std::pair<Column, double> converted[] = {
        {kVHor, m.v_hor_mps}, {kVVert, m.v_vert_mps}, {kDuration, m.duration_s}};
    for (const auto& [c, value] : converted)
      if (index_[c] >= 0 && !std::isfinite(value))
        error_at(field(row, c), std::string(column_name(c)) + " is too large, got " + got(field(row, c).text));
    plan_.maneuvers.push_back(std::move(m));
  }

  // Altitude is the integral of a vertical speed that is linear within each maneuver, so
  // z is a parabola there; its minimum is at an end or where the speed crosses zero upward.
  void check_altitude() {
    const double tolerance_m = plan_.settings.track.empty() ? kDescentWarningBelowM : kRecordedDescentWarningBelowM;
    double z = 0.0, t = 0.0;
    double lowest_z = -tolerance_m, lowest_t = 0.0;
    int lowest_n = 0;
    const auto& ms = plan_.maneuvers;
    for (std::size_t n = 1; n < ms.size(); ++n) {
      const double a = ms[n - 1].v_vert_mps, b = ms[n].v_vert_mps, T = ms[n].duration_s;
      const auto consider = [&](double z_m, double t_s) {
        if (z_m < lowest_z) {
          lowest_z = z_m;
          lowest_t = t_s;
          lowest_n = int(n);
        }
      };
      if (a < 0 && b > 0) {
        const double t_turn = T * a / (a - b);
        consider(z + 0.5 * a * t_turn, t + t_turn);
      }
      z += 0.5 * (a + b) * T;
      t += T;
      consider(z, t);
    }
    if (lowest_n > 0)
      add(ms[std::size_t(lowest_n)].source_line, 0, Severity::Warning,
          "flight descends below the departure level: altitude " + format_metres(lowest_z) +
              " m at t = " + format_clock(lowest_t) + " (maneuver " + std::to_string(lowest_n) + ")");
  }

  TableReadResult finish() {
    TableReadResult result;
    if (error_count_ + syntax_error_count_ == 0 && !plan_.maneuvers.empty()) {
      check_altitude();
      result.plan = std::move(plan_);
    }
    // By line only: on one line, syntax problems (which explain the rest) come first, then
    // the reader's findings in the order it made them (header cells left to right, then
    // what is missing).
    diagnostics_.insert(diagnostics_.begin(), syntax_.begin(), syntax_.end());
    std::stable_sort(diagnostics_.begin(), diagnostics_.end(),
                     [](const Diagnostic& a, const Diagnostic& b) { return a.line < b.line; });
    const int total = error_count_ + syntax_error_count_;
    if (total > kMaxDiagnostics) {
      diagnostics_.resize(std::size_t(kMaxDiagnostics));
      diagnostics_.push_back(
          {file_, 0, 0, Severity::Error,
           "too many errors; showing the first " + std::to_string(kMaxDiagnostics) + " of " + std::to_string(total)});
    }
    result.diagnostics = std::move(diagnostics_);
    return result;
  }

  std::string_view text_;
  const std::string& file_;
  std::vector<Diagnostic> diagnostics_;
  int error_count_ = 0;
  std::vector<Diagnostic> syntax_;  // the tokenizer's problems
  int syntax_error_count_ = 0;
  std::size_t header_size_ = 0;
  std::array<int, kColumnCount> index_{};  // field index of each known column, or -1
  FlightPlan plan_;
};

}  // namespace

TableReadResult read_table_text(std::string_view text, const std::string& file_name) {
  return Reader(text, file_name).run();
}

TableReadResult read_table_file(const std::string& path) {
  const auto fail = [&](int err) {
    TableReadResult r;
    r.diagnostics.push_back({path, 0, 0, Severity::Error, std::string("cannot read file: ") + std::strerror(err)});
    return r;
  };
  errno = 0;
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) return fail(errno ? errno : EIO);
  std::string bytes;
  char buf[1 << 16];
  for (;;) {
    const std::size_t n = std::fread(buf, 1, sizeof buf, file.get());
    bytes.append(buf, n);
    if (bytes.size() > kMaxTableFileBytes) {
      TableReadResult r;
      r.diagnostics.push_back(
          {path, 0, 0, Severity::Error,
           "file is too large for a maneuver table (more than " + std::to_string(kMaxTableFileBytes >> 20) + " MiB)"});
      return r;
    }
    if (n < sizeof buf) break;
  }
  if (std::ferror(file.get())) return fail(errno ? errno : EIO);
  return read_table_text(bytes, path);
}

}  // namespace gyropanel
