#pragma once
// An editable maneuver table that remembers how its file looked, so that saving it changes
// only what was edited: the column order, comment and blank lines where they sit, the
// byte-order mark, the line breaks (CRLF or LF, even mixed), the exact text of every
// untouched cell ("2.50" stays "2.50", a quoted cell stays quoted) and whether the file
// ends with a line break. Opening and saving without edits gives the file back byte for
// byte.
//
// Cells are kept as text, so a table with errors can be opened and fixed; validate() runs
// the reader the CLI uses on the text that would be saved and puts each message on its
// cell. Every edit returns the Change that undoes it, for EditHistory.
//
// Rows are numbered from 0 like the `maneuver` column: row 0 is the initial state.
// Not thread-safe; give a worker thread last_valid_plan() or serialize(), not the document.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "gyropanel/model/diagnostic.hpp"
#include "gyropanel/model/flight_plan.hpp"
#include "gyropanel/model/flight_settings.hpp"
#include "gyropanel/model/table_columns.hpp"

namespace gyropanel {

// ---------------------------------------------------------------- columns

// ColumnKind, ColumnInfo, column_info, column_kind_of: gyropanel/table_columns.hpp

// ---------------------------------------------------------------- records

using RowId = std::uint64_t;  // stable across edits, undo and redo; never 0 for a row

struct Cell {
  std::string text;  // the value, unescaped: what the reader sees and the editor shows
  std::string raw;   // the exact bytes from the file when they differ from
                     // csv::escape_field(text) (extra quotes, spaces around quotes); else ""
  bool operator==(const Cell&) const = default;
};

struct TableRecord {  // the header or one row
  RowId id = 0;
  std::vector<Cell> cells;  // a row of a broken file may have more or fewer than the header
  std::string leading;      // comment/blank lines (and all-empty rows) before it, verbatim
  std::string terminator;   // its line break as read; "" = the document's line break
};

// ---------------------------------------------------------------- changes

inline constexpr std::size_t kHeaderRow = static_cast<std::size_t>(-1);
inline constexpr std::size_t kTrailer = static_cast<std::size_t>(-2);  // text after the last record

// The primitive steps a Change is made of. Each has an exact inverse, which
// TableDocument::apply computes from the document as it is; they store only what an
// edit touched, so a history of thousands of edits of a 1000-row table stays small.
namespace table_edit {
struct SetCell {  // row may be kHeaderRow; column < the record's cell count
  std::size_t row = 0, column = 0;
  Cell cell;
};
struct SetCells {  // replaces a record's whole cell list (padding or trimming a row)
  std::size_t row = 0;
  std::vector<Cell> cells;
};
struct SetLeading {  // row may be kHeaderRow or kTrailer
  std::size_t row = 0;
  std::string text;
};
struct InsertRow {
  std::size_t at = 0;
  TableRecord row;
};
struct EraseRow {
  std::size_t at = 0;
};
struct MoveRow {
  std::size_t from = 0, to = 0;
};
struct InsertColumn {
  std::size_t at = 0;
  Cell header;
  std::vector<std::optional<Cell>> cells;  // one per row; none for rows too short to have it
};
struct EraseColumn {
  std::size_t at = 0;
};
// Renumbers the `maneuver` column after rows were inserted, erased or moved: every row r
// in [from, end) whose cell reads exactly r + old_offset (and is not in `keep`) gets
// r + new_offset. Rows numbered by hand some other way are left alone; `keep` makes the
// inverse exact. O(1) memory however many rows it renumbers.
struct Renumber {
  std::size_t column = 0, from = 0, end = static_cast<std::size_t>(-1);
  long long old_offset = 0, new_offset = 0;
  std::vector<std::size_t> keep;
};
using Step =
    std::variant<SetCell, SetCells, SetLeading, InsertRow, EraseRow, MoveRow, InsertColumn, EraseColumn, Renumber>;
}  // namespace table_edit

// One user edit (or its undo). Treat as opaque: made by TableDocument, kept by EditHistory.
struct Change {
  std::string label;  // "Delete row 3", for the Undo/Redo menu items
  std::vector<table_edit::Step> steps;
  bool empty() const { return steps.empty(); }
  std::size_t memory_bytes() const;  // an estimate, for the history's budget
};

// ---------------------------------------------------------------- validation

enum class ProblemPlace { File, Header, Row };

struct CellDiagnostic {
  Diagnostic diagnostic;  // exactly what the CLI reports for the saved file
  ProblemPlace place = ProblemPlace::File;
  std::size_t row = 0;                // when place == Row
  RowId row_id = 0;                   // when place == Row
  std::optional<std::size_t> column;  // the cell (field index) when it is about one cell
};

struct Validation {
  std::vector<CellDiagnostic> diagnostics;  // errors and warnings in file order
  bool ok = false;                          // no errors: this table flies
};

// ---------------------------------------------------------------- the document

class TableDocument {
 public:
  TableDocument() = default;  // empty text, no header

  // Never fails: a broken table opens with its cells as text (validate() tells what is wrong).
  static TableDocument from_text(std::string_view text, std::string file_path = {});
  // A small valid starter flight, not yet saved anywhere.
  static TableDocument new_from_template();

  // The file this is saved to; "" for a new flight. Set it on Save As.
  const std::string& file_path() const { return file_path_; }
  void set_file_path(std::string path);
  // The file path; without one, the name given to set_unsaved_name() (a built-in flight's
  // "flights/flight1.csv"), or "untitled.csv". What the messages show.
  std::string display_name() const;
  void set_unsaved_name(std::string name);

  // The file's bytes; without edits, exactly the text it was made from.
  std::string serialize() const;
  bool has_bom() const { return has_bom_; }
  bool uses_crlf() const { return crlf_; }

  // Columns (the header record).
  bool has_header() const { return has_header_; }
  std::size_t column_count() const { return has_header_ ? header_.cells.size() : 0; }
  std::string column_name(std::size_t column) const;  // trimmed header text
  ColumnKind column_kind(std::size_t column) const;
  std::optional<std::size_t> find_column(std::string_view name) const;
  std::optional<std::size_t> find_column(ColumnKind kind) const;
  const TableRecord& header() const { return header_; }

  // Rows.
  std::size_t row_count() const { return rows_.size(); }
  const TableRecord& row(std::size_t index) const { return rows_[index]; }
  RowId row_id(std::size_t index) const { return rows_[index].id; }
  std::optional<std::size_t> row_index(RowId id) const;
  // The cell's text; "" when the row has no such cell.
  const std::string& cell_text(std::size_t row, std::size_t column) const;
  const std::string& trailer() const { return trailer_; }

  // Edits. Each applies at once and returns what undoes it; an edit that changes nothing
  // (or has an index out of range) returns an empty Change. Hand the result to
  // EditHistory::record.
  Change set_cell(std::size_t row, std::size_t column, std::string text);
  Change set_cell(std::size_t row, std::string_view column_name, std::string text);
  Change rename_column(std::size_t column, std::string name);
  // A row before `at` (at == row_count() appends) copying the neighbour above (or below
  // for at == 0), with an empty note and a duration > 0 for a maneuver; the `maneuver`
  // column is renumbered.
  Change insert_row(std::size_t at);
  Change duplicate_row(std::size_t row);  // the copy goes right after it
  // The comment lines above a deleted row stay, above the row that takes its place.
  Change delete_row(std::size_t row);
  // The row's comment lines move with it; the `maneuver` column is renumbered.
  Change move_row(std::size_t from, std::size_t to);
  // Adds a column the table lacks at its usual place (roll_deg, pitch_deg, note, ...):
  // numbers start as 0, notes empty, `maneuver` numbered.
  Change add_column(ColumnKind kind);
  Change remove_column(std::size_t column);            // not the last column left
  Change set_note(std::size_t row, std::string text);  // adds the note column if needed
  // Pads a short row with empty cells or drops the extra ones (a "row has 4 fields" error).
  Change fit_row_to_header(std::size_t row);

  // The flight settings: the `#! key = value` lines above the header (in the whole text when
  // there is no header). Settings that do not read are left out; validate() reports them.
  FlightSettings settings() const;
  // Rewrites the lines of the settings that changed, as one step ("Change flight settings"):
  // a changed value is replaced in its line (its spacing, quotes and padding kept), a removed
  // setting loses its line, a new one goes after the line of the key before it (else above the
  // first setting line, else just above the header), in the document's line break. Every other
  // line stays byte for byte; a setting line that does not read stays too (validate() reports it).
  Change set_settings(const FlightSettings& settings);

  // Applies a Change (an undo or a redo) and returns its inverse.
  Change apply(const Change& change);

  // The reader's verdict on serialize(), cached until the next edit. When it is ok, the
  // plan becomes last_valid_plan(): the flight keeps the last valid table while the
  // instructor fixes an error.
  const Validation& validate() const;
  const std::optional<FlightPlan>& last_valid_plan() const;

  // Bumped by every change; a cheap "did anything change since" for the caller.
  std::uint64_t revision() const { return revision_; }

 private:
  table_edit::Step apply_step(table_edit::Step step);
  TableRecord* record_at(std::size_t row);
  std::string* leading_at(std::size_t row);
  RowId next_id() { return ++last_id_; }
  friend class ChangeBuilder;
  friend struct DocumentLayout;

  std::string file_path_;
  std::string unsaved_name_;  // the name of a table with no file, when it has one
  bool has_bom_ = false;
  bool crlf_ = false;
  bool trailing_newline_ = true;  // the last record ends with a line break
  bool has_header_ = false;
  TableRecord header_;
  std::vector<TableRecord> rows_;
  std::string trailer_;  // everything after the last record's line break
  RowId last_id_ = 0;
  std::uint64_t revision_ = 0;

  mutable std::uint64_t validated_revision_ = ~std::uint64_t(0);
  mutable Validation validation_;
  mutable std::optional<FlightPlan> last_valid_plan_;
};

}  // namespace gyropanel
