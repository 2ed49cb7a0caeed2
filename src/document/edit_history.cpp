// Undo/redo stacks of inverse changes, a save point, typing merged into one step.
#include "gyropanel/document/edit_history.hpp"

#include <utility>
#include <variant>

namespace gyropanel {
namespace {

const std::string kNoLabel;

const table_edit::SetCell* single_cell_edit(const Change& c) {
  if (c.steps.size() != 1) return nullptr;
  return std::get_if<table_edit::SetCell>(&c.steps.front());
}

}  // namespace

void EditHistory::record(Change undo, Merge merge) {
  if (undo.empty()) return;
  if (!redo_.empty()) {
    for (const Entry& e : redo_) bytes_ -= e.bytes;
    redo_.clear();
    if (saved_depth_ && *saved_depth_ > undo_.size()) saved_depth_.reset();  // it was a redo away
  }
  // Typing on in the same cell: the step already holds the text before the typing began,
  // which is all an undo needs. Never across the save point, so undo can still reach it.
  if (merge == Merge::Typing && typing_open_ && !undo_.empty() && saved_depth_ != undo_.size()) {
    const auto* top = single_cell_edit(undo_.back().change);
    const auto* now = single_cell_edit(undo);
    if (top && now && top->row == now->row && top->column == now->column) return;
  }
  typing_open_ = merge == Merge::Typing;
  undo_.push_back(entry(std::move(undo)));
  bytes_ += undo_.back().bytes;
  trim_to_budget();
}

EditHistory::Entry EditHistory::entry(Change c) {
  const std::size_t bytes = c.memory_bytes();
  return Entry{std::move(c), bytes};
}

void EditHistory::trim_to_budget() {
  while (bytes_ > budget_bytes_ && undo_.size() > 1) {
    bytes_ -= undo_.front().bytes;
    undo_.pop_front();
    if (saved_depth_) {
      if (*saved_depth_ == 0)
        saved_depth_.reset();
      else
        --*saved_depth_;
    }
  }
}

bool EditHistory::undo(TableDocument& doc) {
  if (undo_.empty()) return false;
  typing_open_ = false;
  Entry step = std::move(undo_.back());
  undo_.pop_back();
  bytes_ -= step.bytes;
  redo_.push_back(entry(doc.apply(step.change)));
  bytes_ += redo_.back().bytes;
  return true;
}

bool EditHistory::redo(TableDocument& doc) {
  if (redo_.empty()) return false;
  typing_open_ = false;
  Entry step = std::move(redo_.back());
  redo_.pop_back();
  bytes_ -= step.bytes;
  undo_.push_back(entry(doc.apply(step.change)));
  bytes_ += undo_.back().bytes;
  return true;
}

const std::string& EditHistory::undo_label() const { return undo_.empty() ? kNoLabel : undo_.back().change.label; }
const std::string& EditHistory::redo_label() const { return redo_.empty() ? kNoLabel : redo_.back().change.label; }

void EditHistory::mark_saved() {
  saved_depth_ = undo_.size();
  typing_open_ = false;
}

void EditHistory::clear(bool saved) {
  undo_.clear();
  redo_.clear();
  bytes_ = 0;
  typing_open_ = false;
  saved_depth_ = saved ? std::optional<std::size_t>(0) : std::nullopt;
}

}  // namespace gyropanel
