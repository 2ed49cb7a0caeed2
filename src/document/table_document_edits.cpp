// The user-level edits of a TableDocument, each built from primitive steps that are
// applied at once; the inverses collected on the way make the Change that undoes it.
#include <algorithm>
#include <charconv>
#include <utility>

#include "gyropanel/document/table_document.hpp"

namespace gyropanel {

class ChangeBuilder {
 public:
  ChangeBuilder(TableDocument& doc, std::string label) : doc_(doc) { undo_.label = std::move(label); }
  void run(table_edit::Step step) { undo_.steps.push_back(doc_.apply_step(std::move(step))); }
  Change finish() {
    std::reverse(undo_.steps.begin(), undo_.steps.end());
    return std::move(undo_);
  }
  const TableDocument& doc() const { return doc_; }

 private:
  TableDocument& doc_;
  Change undo_;
};

namespace {

using namespace table_edit;

std::string row_label(std::string_view what, std::size_t row) {
  return std::string(what) + " row " + std::to_string(row);
}

std::optional<double> number_in(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return v;
}

bool reads_as(const Cell& cell, long long number) { return cell.raw.empty() && cell.text == std::to_string(number); }

Cell number_cell(long long n) { return Cell{std::to_string(n), {}}; }

// A maneuver (row > 0) needs a duration > 0; copying row 0's 0 would make an error.
void ensure_positive_duration(const TableDocument& doc, std::vector<Cell>& cells) {
  const auto col = doc.find_column(ColumnKind::DurationMin);
  if (!col || *col >= cells.size()) return;
  const auto v = number_in(cells[*col].text);
  if (!v || !(*v > 0)) cells[*col] = Cell{"1", {}};
}

// Adds `kind` before the first known column that usually comes after it.
void add_column_steps(ChangeBuilder& b, ColumnKind kind) {
  const TableDocument& doc = b.doc();
  std::size_t at = doc.column_count();
  for (std::size_t c = 0; c < doc.column_count(); ++c) {
    const ColumnKind k = doc.column_kind(c);
    if (k != ColumnKind::Unknown && k > kind) {
      at = c;
      break;
    }
  }
  InsertColumn step{at, Cell{std::string(column_info(kind).name), {}}, {}};
  step.cells.resize(doc.row_count());
  for (std::size_t r = 0; r < doc.row_count(); ++r) {
    if (doc.row(r).cells.size() < at) continue;  // a short row of a broken file
    if (kind == ColumnKind::Maneuver)
      step.cells[r] = number_cell(static_cast<long long>(r));
    else if (column_info(kind).numeric)
      step.cells[r] = Cell{"0", {}};
    else
      step.cells[r] = Cell{};
  }
  b.run(std::move(step));
}

void renumber_from(ChangeBuilder& b, std::size_t from, long long old_offset) {
  if (const auto col = b.doc().find_column(ColumnKind::Maneuver))
    b.run(Renumber{*col, from, static_cast<std::size_t>(-1), old_offset, 0, {}});
}

}  // namespace

Change TableDocument::set_cell(std::size_t row, std::size_t column, std::string text) {
  if (!has_header_ || row >= rows_.size()) return {};
  const std::vector<Cell>& cells = rows_[row].cells;
  if (column >= std::max(column_count(), cells.size())) return {};
  if (column < cells.size() && cells[column].text == text) return {};  // keeps its raw bytes
  const std::string name = column < column_count() ? column_name(column) : "cell " + std::to_string(column + 1);
  ChangeBuilder b(*this, "Edit " + name + " in row " + std::to_string(row));
  if (column >= cells.size()) {
    std::vector<Cell> padded = cells;
    padded.resize(column + 1);
    b.run(SetCells{row, std::move(padded)});
  }
  b.run(SetCell{row, column, Cell{std::move(text), {}}});
  return b.finish();
}

Change TableDocument::set_cell(std::size_t row, std::string_view column_name, std::string text) {
  const auto column = find_column(column_name);
  if (!column) return {};
  return set_cell(row, *column, std::move(text));
}

Change TableDocument::rename_column(std::size_t column, std::string name) {
  if (column >= column_count() || header_.cells[column].text == name) return {};
  ChangeBuilder b(*this, "Rename column " + column_name(column) + " to " + name);
  b.run(SetCell{kHeaderRow, column, Cell{std::move(name), {}}});
  return b.finish();
}

Change TableDocument::insert_row(std::size_t at) {
  if (!has_header_ || at > rows_.size()) return {};
  const TableRecord* source = at > 0 ? &rows_[at - 1] : (rows_.empty() ? nullptr : &rows_[0]);
  TableRecord row;
  row.id = next_id();
  for (std::size_t c = 0; c < column_count(); ++c) {
    const ColumnKind kind = column_kind(c);
    if (kind == ColumnKind::Maneuver)
      row.cells.push_back(number_cell(static_cast<long long>(at)));
    else if (kind == ColumnKind::Note)
      row.cells.emplace_back();
    else if (source && c < source->cells.size())
      row.cells.push_back(source->cells[c]);
    else
      row.cells.push_back(Cell{column_info(kind).numeric ? "0" : "", {}});
  }
  if (at > 0) ensure_positive_duration(*this, row.cells);
  ChangeBuilder b(*this, row_label("Insert", at));
  b.run(InsertRow{at, std::move(row)});
  renumber_from(b, at + 1, -1);
  return b.finish();
}

Change TableDocument::duplicate_row(std::size_t index) {
  if (!has_header_ || index >= rows_.size()) return {};
  TableRecord copy;
  copy.id = next_id();
  copy.cells = rows_[index].cells;  // not its comment lines nor its line break
  if (const auto col = find_column(ColumnKind::Maneuver); col && *col < copy.cells.size())
    copy.cells[*col] = number_cell(static_cast<long long>(index + 1));
  ensure_positive_duration(*this, copy.cells);
  ChangeBuilder b(*this, row_label("Duplicate", index));
  b.run(InsertRow{index + 1, std::move(copy)});
  renumber_from(b, index + 2, -1);
  return b.finish();
}

Change TableDocument::delete_row(std::size_t index) {
  if (index >= rows_.size()) return {};
  ChangeBuilder b(*this, row_label("Delete", index));
  if (!rows_[index].leading.empty()) {
    const std::size_t next = index + 1 < rows_.size() ? index + 1 : kTrailer;
    b.run(SetLeading{next, rows_[index].leading + *leading_at(next)});
    b.run(SetLeading{index, {}});
  }
  b.run(EraseRow{index});
  renumber_from(b, index, +1);
  return b.finish();
}

Change TableDocument::move_row(std::size_t from, std::size_t to) {
  if (from >= rows_.size() || to >= rows_.size() || from == to) return {};
  const auto col = find_column(ColumnKind::Maneuver);
  // A row numbered right for where it was gets the number of where it goes.
  const bool renumber_moved =
      col && *col < rows_[from].cells.size() && reads_as(rows_[from].cells[*col], static_cast<long long>(from));
  ChangeBuilder b(*this, "Move row " + std::to_string(from) + " to " + std::to_string(to));
  b.run(MoveRow{from, to});
  if (col) {  // the rows in between shifted by one
    if (from < to)
      b.run(Renumber{*col, from, to, +1, 0, {}});
    else
      b.run(Renumber{*col, to + 1, from + 1, -1, 0, {}});
    if (renumber_moved) b.run(SetCell{to, *col, number_cell(static_cast<long long>(to))});
  }
  return b.finish();
}

Change TableDocument::add_column(ColumnKind kind) {
  if (!has_header_ || kind == ColumnKind::Unknown || find_column(kind)) return {};
  ChangeBuilder b(*this, "Add column " + std::string(column_info(kind).name));
  add_column_steps(b, kind);
  return b.finish();
}

Change TableDocument::remove_column(std::size_t column) {
  if (column >= column_count() || column_count() <= 1) return {};
  ChangeBuilder b(*this, "Remove column " + column_name(column));
  b.run(EraseColumn{column});
  return b.finish();
}

Change TableDocument::set_note(std::size_t index, std::string text) {
  if (!has_header_ || index >= rows_.size()) return {};
  auto col = find_column(ColumnKind::Note);
  if (col && cell_text(index, *col) == text && *col < rows_[index].cells.size()) return {};
  ChangeBuilder b(*this, row_label("Edit note in", index));
  if (!col) {
    add_column_steps(b, ColumnKind::Note);
    col = find_column(ColumnKind::Note);
  }
  if (*col >= rows_[index].cells.size()) {
    std::vector<Cell> padded = rows_[index].cells;
    padded.resize(*col + 1);
    b.run(SetCells{index, std::move(padded)});
  }
  b.run(SetCell{index, *col, Cell{std::move(text), {}}});
  return b.finish();
}

Change TableDocument::fit_row_to_header(std::size_t index) {
  if (!has_header_ || index >= rows_.size() || rows_[index].cells.size() == column_count()) return {};
  std::vector<Cell> cells = rows_[index].cells;
  cells.resize(column_count());
  ChangeBuilder b(*this, "Fit row " + std::to_string(index) + " to the header");
  b.run(SetCells{index, std::move(cells)});
  return b.finish();
}

}  // namespace gyropanel
