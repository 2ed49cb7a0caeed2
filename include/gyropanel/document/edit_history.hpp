#pragma once
// Undo and redo for a TableDocument, and whether it differs from what was last saved.
//
// Every edit of the document returns the Change that undoes it; record() keeps it. Undo
// applies it and keeps the inverse for redo, so each step is stored once, as small as the
// edit (a cell's old text, a deleted row), never as a copy of the table. Oldest steps are
// dropped when the history outgrows its memory budget.
//
//   history.record(doc.set_cell(row, col, text), EditHistory::Merge::Typing);
//   if (ctrl_z) history.undo(doc);
#include <cstddef>
#include <deque>
#include <optional>
#include <string>

#include "gyropanel/document/table_document.hpp"

namespace gyropanel {

class EditHistory {
 public:
  static constexpr std::size_t kDefaultBudgetBytes = std::size_t(64) << 20;

  explicit EditHistory(std::size_t budget_bytes = kDefaultBudgetBytes) : budget_bytes_(budget_bytes) {}

  enum class Merge {
    No,      // its own undo step
    Typing,  // joins the previous step when that was typing in the same cell
  };

  // Keeps what undoes an edit just made; clears the redo steps. Empty changes are ignored.
  void record(Change undo, Merge merge = Merge::No);
  // Typing in a new cell starts a new step anyway; call this when the cell loses focus.
  void end_typing() { typing_open_ = false; }

  bool undo(TableDocument& doc);  // false when there is nothing to undo
  bool redo(TableDocument& doc);
  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }
  // "Delete row 3" (for "Undo Delete row 3"); "" when there is none.
  const std::string& undo_label() const;
  const std::string& redo_label() const;

  // The document as it is now is what the file holds (after open or save).
  void mark_saved();
  // The document differs from the file and no undo gets back to it (a restored recovery).
  void mark_unsaved() { saved_depth_.reset(); }
  // True when the document differs from the saved state (undoing back to it cleans it).
  bool dirty() const { return saved_depth_ != undo_.size(); }

  // Forgets every step: a new document was opened (saved) or made (not saved).
  void clear(bool saved = true);

  std::size_t undo_count() const { return undo_.size(); }
  std::size_t redo_count() const { return redo_.size(); }
  std::size_t memory_bytes() const { return bytes_; }

 private:
  struct Entry {
    Change change;
    std::size_t bytes = 0;  // its memory_bytes() when it was stored
  };
  static Entry entry(Change c);
  void trim_to_budget();

  std::size_t budget_bytes_;
  std::deque<Entry> undo_, redo_;
  std::size_t bytes_ = 0;
  // undo_.size() at which the document equals the file; none when no undo/redo reaches it.
  std::optional<std::size_t> saved_depth_ = 0;
  bool typing_open_ = false;
};

}  // namespace gyropanel
