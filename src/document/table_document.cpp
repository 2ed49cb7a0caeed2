// TableDocument: the column table, accessors and the primitive steps with their inverses.
// Loading and saving are in table_document_io.cpp, the user-level edits in
// table_document_edits.cpp, validation in table_document_validate.cpp.
#include "gyropanel/document/table_document.hpp"

#include <algorithm>
#include <array>
#include <type_traits>
#include <utility>

#include "gyropanel/model/text_util.hpp"

namespace gyropanel {
namespace {

const std::string kEmpty;

std::size_t cell_bytes(const Cell& c) { return sizeof(Cell) + c.text.capacity() + c.raw.capacity(); }
std::size_t record_size_bytes(const TableRecord& r) {
  std::size_t n = sizeof(TableRecord) + r.leading.capacity() + r.terminator.capacity();
  for (const Cell& c : r.cells) n += cell_bytes(c);
  return n;
}

}  // namespace

std::size_t Change::memory_bytes() const {
  std::size_t n = sizeof(Change) + label.capacity();
  for (const table_edit::Step& s : steps) {
    n += sizeof(table_edit::Step);
    std::visit(
        [&](const auto& step) {
          using T = std::decay_t<decltype(step)>;
          if constexpr (std::is_same_v<T, table_edit::SetCell>)
            n += cell_bytes(step.cell);
          else if constexpr (std::is_same_v<T, table_edit::SetCells>)
            for (const Cell& c : step.cells) n += cell_bytes(c);
          else if constexpr (std::is_same_v<T, table_edit::SetLeading>)
            n += step.text.capacity();
          else if constexpr (std::is_same_v<T, table_edit::InsertRow>)
            n += record_size_bytes(step.row);
          else if constexpr (std::is_same_v<T, table_edit::InsertColumn>) {
            n += cell_bytes(step.header);
            for (const auto& c : step.cells) n += c ? cell_bytes(*c) : sizeof(c);
          } else if constexpr (std::is_same_v<T, table_edit::Renumber>)
            n += step.keep.capacity() * sizeof(std::size_t);
        },
        s);
  }
  return n;
}

// ---------------------------------------------------------------- accessors

void TableDocument::set_file_path(std::string path) {
  file_path_ = std::move(path);
  validated_revision_ = ~std::uint64_t(0);  // the messages name the file
}

std::string TableDocument::display_name() const {
  if (!file_path_.empty()) return file_path_;
  return unsaved_name_.empty() ? std::string("untitled.csv") : unsaved_name_;
}

void TableDocument::set_unsaved_name(std::string name) {
  unsaved_name_ = std::move(name);
  if (file_path_.empty()) validated_revision_ = ~std::uint64_t(0);  // the messages name it
}

std::string TableDocument::column_name(std::size_t column) const {
  if (column >= column_count()) return {};
  return std::string(trim(header_.cells[column].text));
}

ColumnKind TableDocument::column_kind(std::size_t column) const {
  if (column >= column_count()) return ColumnKind::Unknown;
  return column_kind_of(header_.cells[column].text);
}

std::optional<std::size_t> TableDocument::find_column(std::string_view name) const {
  for (std::size_t c = 0; c < column_count(); ++c)
    if (trim(header_.cells[c].text) == trim(name)) return c;
  return std::nullopt;
}

std::optional<std::size_t> TableDocument::find_column(ColumnKind kind) const {
  if (kind == ColumnKind::Unknown) return std::nullopt;
  return find_column(column_info(kind).name);
}

std::optional<std::size_t> TableDocument::row_index(RowId id) const {
  for (std::size_t r = 0; r < rows_.size(); ++r)
    if (rows_[r].id == id) return r;
  return std::nullopt;
}

const std::string& TableDocument::cell_text(std::size_t row, std::size_t column) const {
  if (row >= rows_.size() || column >= rows_[row].cells.size()) return kEmpty;
  return rows_[row].cells[column].text;
}

TableRecord* TableDocument::record_at(std::size_t row) {
  if (row == kHeaderRow) return has_header_ ? &header_ : nullptr;
  return row < rows_.size() ? &rows_[row] : nullptr;
}

std::string* TableDocument::leading_at(std::size_t row) {
  if (row == kTrailer) return &trailer_;
  TableRecord* r = record_at(row);
  return r ? &r->leading : nullptr;
}

// ---------------------------------------------------------------- steps

Change TableDocument::apply(const Change& change) {
  Change inverse;
  inverse.label = change.label;
  inverse.steps.reserve(change.steps.size());
  for (const table_edit::Step& step : change.steps) inverse.steps.push_back(apply_step(step));
  std::reverse(inverse.steps.begin(), inverse.steps.end());
  return inverse;
}

// Steps come from this document's own edits, undone and redone in order, so their indexes
// are valid; a step that is not (a bug) changes nothing rather than corrupt memory.
table_edit::Step TableDocument::apply_step(table_edit::Step step) {
  using namespace table_edit;
  ++revision_;
  return std::visit(
      [&](auto& s) -> Step {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, SetCell>) {
          TableRecord* r = record_at(s.row);
          if (r && s.column < r->cells.size()) std::swap(r->cells[s.column], s.cell);
          return std::move(s);
        } else if constexpr (std::is_same_v<T, SetCells>) {
          if (TableRecord* r = record_at(s.row)) std::swap(r->cells, s.cells);
          return std::move(s);
        } else if constexpr (std::is_same_v<T, SetLeading>) {
          if (std::string* text = leading_at(s.row)) std::swap(*text, s.text);
          return std::move(s);
        } else if constexpr (std::is_same_v<T, InsertRow>) {
          const std::size_t at = std::min(s.at, rows_.size());
          rows_.insert(rows_.begin() + std::ptrdiff_t(at), std::move(s.row));
          return EraseRow{at};
        } else if constexpr (std::is_same_v<T, EraseRow>) {
          if (s.at >= rows_.size()) return InsertRow{s.at, {}};
          InsertRow inverse{s.at, std::move(rows_[s.at])};
          rows_.erase(rows_.begin() + std::ptrdiff_t(s.at));
          return inverse;
        } else if constexpr (std::is_same_v<T, MoveRow>) {
          if (s.from < rows_.size() && s.to < rows_.size() && s.from != s.to) {
            const auto first = rows_.begin();
            if (s.from < s.to)
              std::rotate(first + std::ptrdiff_t(s.from), first + std::ptrdiff_t(s.from) + 1,
                          first + std::ptrdiff_t(s.to) + 1);
            else
              std::rotate(first + std::ptrdiff_t(s.to), first + std::ptrdiff_t(s.from),
                          first + std::ptrdiff_t(s.from) + 1);
          }
          return MoveRow{s.to, s.from};
        } else if constexpr (std::is_same_v<T, InsertColumn>) {
          if (!has_header_ || s.at > header_.cells.size()) return EraseColumn{s.at};
          header_.cells.insert(header_.cells.begin() + std::ptrdiff_t(s.at), std::move(s.header));
          for (std::size_t r = 0; r < rows_.size() && r < s.cells.size(); ++r) {
            auto& cells = rows_[r].cells;
            if (s.cells[r] && s.at <= cells.size())
              cells.insert(cells.begin() + std::ptrdiff_t(s.at), std::move(*s.cells[r]));
          }
          return EraseColumn{s.at};
        } else if constexpr (std::is_same_v<T, EraseColumn>) {
          InsertColumn inverse{s.at, {}, {}};
          if (!has_header_ || s.at >= header_.cells.size()) return inverse;
          inverse.header = std::move(header_.cells[s.at]);
          header_.cells.erase(header_.cells.begin() + std::ptrdiff_t(s.at));
          inverse.cells.resize(rows_.size());
          for (std::size_t r = 0; r < rows_.size(); ++r) {
            auto& cells = rows_[r].cells;
            if (s.at >= cells.size()) continue;
            inverse.cells[r] = std::move(cells[s.at]);
            cells.erase(cells.begin() + std::ptrdiff_t(s.at));
          }
          return inverse;
        } else {
          static_assert(std::is_same_v<T, Renumber>);
          Renumber inverse{s.column, s.from, s.end, s.new_offset, s.old_offset, {}};
          std::size_t k = 0;  // s.keep is sorted
          for (std::size_t r = s.from; r < std::min(s.end, rows_.size()); ++r) {
            auto& cells = rows_[r].cells;
            if (s.column >= cells.size()) continue;
            Cell& cell = cells[s.column];
            while (k < s.keep.size() && s.keep[k] < r) ++k;
            const bool kept = k < s.keep.size() && s.keep[k] == r;
            const long long pos = static_cast<long long>(r);
            if (!kept && cell.raw.empty() && cell.text == std::to_string(pos + s.old_offset)) {
              cell.text = std::to_string(pos + s.new_offset);
            } else if (cell.raw.empty() && cell.text == std::to_string(pos + s.new_offset)) {
              inverse.keep.push_back(r);  // left alone but would look renumbered to the inverse
            }
          }
          return inverse;
        }
      },
      step);
}

}  // namespace gyropanel
