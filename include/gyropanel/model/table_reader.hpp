#pragma once
// Reads a maneuver table (flights/*.csv) into a FlightPlan; every problem found becomes a
// Diagnostic with file, line and column. See docs/file-format.md for the format.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gyropanel/model/diagnostic.hpp"
#include "gyropanel/model/flight_plan.hpp"

namespace gyropanel {

// At most this many diagnostics are returned; one more line then says how many there were.
inline constexpr int kMaxDiagnostics = 100;
// read_table_file refuses bigger files (a 100 000-row table is about 5 MB).
inline constexpr std::size_t kMaxTableFileBytes = std::size_t(64) << 20;

// The warning "flight descends below the departure level" is given for dips deeper than
// 5 cm (below, the rounding of the table shows); in a table fitted to a recorded track (one
// with a `#! track` setting) only for dips deeper than the import's default vertical tolerance,
// which the fixes' own noise about a field reaches.
inline constexpr double kDescentWarningBelowM = 0.05;
inline constexpr double kRecordedDescentWarningBelowM = 12.0;

struct TableReadResult {
  std::optional<FlightPlan> plan;       // set iff there are no errors
  std::vector<Diagnostic> diagnostics;  // errors and warnings, in file order
};

// Parses text already in memory; file_name is used in the diagnostics only.
TableReadResult read_table_text(std::string_view text, const std::string& file_name);

// Why `text` cannot be a table's text at all: UTF-16 or UTF-32, or binary (a NUL byte). A
// whole-file error (the editor refuses to open such a file); nothing when it is text, which
// says nothing yet about its table.
std::optional<Diagnostic> find_not_text(std::string_view text, const std::string& file_name);

// Reads and parses a file; an unreadable file is an error diagnostic, never an exception.
TableReadResult read_table_file(const std::string& path);

}  // namespace gyropanel
