#pragma once
// The side pane right of the panel: the table editor (tab "Table") over EditorSession, and the
// editor's dialogs (unsaved changes, Save As, recovery, a file changed on disk).
#include <cstdint>
#include <string>
#include <unordered_map>

#include <imgui.h>

#include "gyropanel/render/analysis_views.hpp"
#include "gyropanel/document/table_document.hpp"

namespace gyropanel::app {

struct Cockpit;

// What the table widget keeps between frames.
struct TablePanelState {
  RowId selected = 0;  // the row the row buttons act on; 0 = none
  // A cell to give the keyboard to (and scroll to), from a click on a message.
  RowId focus_row = 0;
  std::size_t focus_column = 0;
  bool focus_pending = false;
  bool scroll_pending = false;
  // Messages by cell, rebuilt when the table changes: key_of(row, column).
  std::uint64_t indexed_revision = ~std::uint64_t(0);
  std::string indexed_path;
  std::unordered_map<std::uint64_t, std::string> problems;
  std::unordered_map<std::uint64_t, bool> problem_is_error;
  // The header cell being renamed, and its text.
  int rename_column = -1;
  std::string rename_text;

  static std::uint64_t key_of(std::size_t row, long long column) {  // column -1: the whole row
    const std::uint64_t r = row == kHeaderRow ? 0 : std::uint64_t(row) + 1;
    return (r << 16) | std::uint64_t(column + 1);
  }
  void reset() { *this = TablePanelState{}; }
};

// Draws the pane into the rectangle [min, max] of the main viewport.
void draw_side_pane(Cockpit& app, ImVec2 min, ImVec2 max);
// The splitter on the pane's left edge: dragging it changes the pane's width.
void draw_pane_splitter(Cockpit& app, ImVec2 min, ImVec2 max);
// A tab of analysis views (Path, Speed, Displacement, Convergence) for the flight flown.
void draw_analysis_tab(Cockpit& app, AnalysisView view);
// The modal questions of the editor; call once per frame after the other windows.
void draw_editor_dialogs(Cockpit& app);

}  // namespace gyropanel::app
