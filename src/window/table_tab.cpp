// The side pane's tab "Table": the maneuver-table editor. The table is an ImGui table with a
// typed cell per value; edits go through EditorSession (undo, validation, background
// re-simulation). Only the rows on screen are submitted (ImGuiListClipper), so a table of
// thousands of rows costs the same per frame as a small one.
#include <algorithm>
#include <cfloat>
#include <cstdio>
#include <optional>
#include <string>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "gyropanel/model/diagnostic.hpp"
#include "gyropanel/window/cockpit.hpp"
#include "gyropanel/window/editor_panel.hpp"

namespace gyropanel::window {

namespace {

constexpr ImU32 kBadCell = IM_COL32(140, 32, 32, 255);
constexpr ImU32 kBadCellHovered = IM_COL32(170, 45, 45, 255);
constexpr ImU32 kWarnCell = IM_COL32(120, 95, 20, 255);
constexpr ImU32 kCurrentRow = IM_COL32(255, 170, 30, 48);

// Something the table asked for while it was being drawn, done after it.
struct Deferred {
  enum Kind {
    None,
    SetCell,
    InsertRow,
    DuplicateRow,
    DeleteRow,
    MoveRow,
    AddColumn,
    RemoveColumn,
    RenameColumn,
    FitRow,
    Seek
  };
  Deferred() = default;
  Deferred(Kind k, std::size_t r, std::size_t t = 0) : kind(k), row(r), to(t) {}
  Kind kind = None;
  std::size_t row = 0, column = 0, to = 0;
  std::string text;
  ColumnKind column_kind = ColumnKind::Unknown;
  double t_s = 0;
};

void index_problems(const EditorSession& ed, TablePanelState& ui) {
  const TableDocument& doc = ed.doc();
  if (ui.indexed_revision == doc.revision() && ui.indexed_path == doc.file_path()) return;
  ui.indexed_revision = doc.revision();
  ui.indexed_path = doc.file_path();
  ui.problems.clear();
  ui.problem_is_error.clear();
  for (const CellDiagnostic& d : ed.validation().diagnostics) {
    std::uint64_t key;
    if (d.place == ProblemPlace::Row)
      key = TablePanelState::key_of(d.row, d.column ? (long long)*d.column : -1);
    else if (d.place == ProblemPlace::Header)
      key = TablePanelState::key_of(kHeaderRow, d.column ? (long long)*d.column : -1);
    else
      continue;  // about the file: in the list only
    std::string& m = ui.problems[key];
    if (!m.empty()) m += "\n";
    m += d.diagnostic.message;
    ui.problem_is_error[key] = ui.problem_is_error[key] || d.diagnostic.severity == Severity::Error;
  }
}

const std::string* problem_at(const TablePanelState& ui, std::size_t row, long long column, bool* error) {
  const auto it = ui.problems.find(TablePanelState::key_of(row, column));
  if (it == ui.problems.end()) return nullptr;
  if (error) *error = ui.problem_is_error.at(it->first);
  return &it->second;
}

std::string header_label(const TableDocument& doc, std::size_t c) { return doc.column_name(c); }

std::string fmt_count(long long n) {  // 2 000 001
  std::string s = std::to_string(n), out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (i && (s.size() - i) % 3 == 0) out += ' ';
    out += s[i];
  }
  return out;
}

// New, Save, Save As, Undo and Redo.
void file_buttons(Cockpit& app) {
  EditorSession& ed = *app.editor_pane.editor;
  if (ImGui::Button("New")) app.guarded({Cockpit::Step::New});
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("A new flight from a template (Ctrl+N)");
  ImGui::SameLine();
  if (ImGui::Button("Save")) app.save();
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(ed.has_file() ? "Ctrl+S" : "Ctrl+S (this table has no file yet: Save As)");
  ImGui::SameLine();
  if (ImGui::Button("Save As...")) {
    app.dialogs.save_as.then = {};
    app.dialogs.save_as.requested = true;
  }
  ImGui::SameLine();
  ImGui::TextDisabled("|");
  ImGui::SameLine();
  ImGui::BeginDisabled(!ed.history().can_undo());
  if (ImGui::Button("Undo")) app.undo();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled) && ed.history().can_undo())
    ImGui::SetTooltip("Undo %s (Ctrl+Z)", ed.history().undo_label().c_str());
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!ed.history().can_redo());
  if (ImGui::Button("Redo")) app.redo();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled) && ed.history().can_redo())
    ImGui::SetTooltip("Redo %s (Ctrl+Shift+Z, Ctrl+Y)", ed.history().redo_label().c_str());
  ImGui::EndDisabled();
}

// The row buttons: on the selected one (insert appends when none is).
void row_buttons(const TableDocument& doc, Deferred& act, std::optional<std::size_t> sel) {
  const std::size_t rows = doc.row_count();
  if (ImGui::Button("+ Row")) {
    act.kind = Deferred::InsertRow;
    act.row = sel ? *sel + 1 : rows;
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Insert a row below the selected one (it copies the row above)");
  ImGui::SameLine();
  ImGui::BeginDisabled(!sel);
  if (ImGui::Button("Insert above")) {
    act.kind = Deferred::InsertRow;
    act.row = *sel;
  }
  ImGui::SameLine();
  if (ImGui::Button("Duplicate")) {
    act.kind = Deferred::DuplicateRow;
    act.row = *sel;
  }
  ImGui::SameLine();
  if (ImGui::Button("Delete")) {
    act.kind = Deferred::DeleteRow;
    act.row = *sel;
  }
  ImGui::SameLine();
  ImGui::BeginDisabled(!sel || *sel == 0);
  if (ImGui::ArrowButton("##up", ImGuiDir_Up)) {
    act.kind = Deferred::MoveRow;
    act.row = *sel;
    act.to = *sel - 1;
  }
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("Move the row up");
  ImGui::SameLine();
  ImGui::BeginDisabled(!sel || *sel + 1 >= rows);
  if (ImGui::ArrowButton("##down", ImGuiDir_Down)) {
    act.kind = Deferred::MoveRow;
    act.row = *sel;
    act.to = *sel + 1;
  }
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("Move the row down");
  ImGui::EndDisabled();
}

// Columns...: the optional columns, added or removed.
void columns_menu(const TableDocument& doc, Deferred& act) {
  if (ImGui::Button("Columns...")) ImGui::OpenPopup("##columns");
  if (ImGui::BeginPopup("##columns")) {
    ImGui::TextDisabled("Optional columns");
    for (ColumnKind k : {ColumnKind::Maneuver, ColumnKind::RollDeg, ColumnKind::PitchDeg, ColumnKind::Note}) {
      const ColumnInfo& info = column_info(k);
      const std::optional<std::size_t> at = doc.find_column(k);
      std::string label(info.name);
      if (!info.unit.empty()) label += " (" + std::string(info.unit) + ")";
      if (ImGui::MenuItem(label.c_str(), nullptr, at.has_value())) {
        if (at) {
          act.kind = Deferred::RemoveColumn;
          act.column = *at;
        } else {
          act.kind = Deferred::AddColumn;
          act.column_kind = k;
        }
      }
    }
    ImGui::EndPopup();
  }
}

void toolbar(Cockpit& app, Deferred& act, std::optional<std::size_t> sel) {
  file_buttons(app);
  row_buttons(app.editor_pane.editor->doc(), act, sel);
  ImGui::SameLine();
  columns_menu(app.editor_pane.editor->doc(), act);
}

// One line under the buttons, so the table does not jump: a fresh message (saved, undone,
// reloaded) for a few seconds, else the table's errors, else how the flight was simulated.
void status_line(Cockpit& app) {
  EditorSession& ed = *app.editor_pane.editor;
  const Validation& v = ed.validation();
  int errors = 0, warnings = 0;
  for (const auto& d : v.diagnostics) (d.diagnostic.severity == Severity::Error ? errors : warnings)++;
  char line[512];
  std::string tip;
  ImVec4 colour = ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled);
  if (!app.editor_pane.status.empty() && ImGui::GetTime() < app.editor_pane.status_until) {
    std::snprintf(line, sizeof line, "%s", app.editor_pane.status.c_str());
    colour = ImGui::GetStyleColorVec4(ImGuiCol_Text);
    tip = app.editor_pane.status;
  } else if (!ed.has_valid_plan()) {
    const std::string flown = app.replay.session ? app.replay.session->source : std::string("nothing");
    std::snprintf(line, sizeof line, "%d error%s: this table cannot fly yet; the panel flies %s", errors,
                  errors == 1 ? "" : "s", ed.has_flown() ? "its last valid version" : flown.c_str());
    colour = kErrorText;
  } else if (errors) {
    std::snprintf(line, sizeof line, "%d error%s: the panel flies the last valid table until %s fixed", errors,
                  errors == 1 ? "" : "s", errors == 1 ? "it is" : "they are");
    colour = kErrorText;
  } else if (const SimResult* r = ed.last_result()) {
    const long long samples = (long long)r->trajectory->samples().size();
    const bool busy = ed.simulating();
    if (r->steps_per_maneuver < r->steps_requested)
      std::snprintf(line, sizeof line, "n_p %d (of %d), %s samples, %.0f ms%s", r->steps_per_maneuver,
                    r->steps_requested, fmt_count(samples).c_str(), r->latency_ms, busy ? "; refining..." : "");
    else
      std::snprintf(line, sizeof line, "n_p %d, %s samples, simulated in %.0f ms%s", r->steps_per_maneuver,
                    fmt_count(samples).c_str(), r->latency_ms, busy ? "; simulating..." : "");
    char t[400];
    std::snprintf(t, sizeof t,
                  "n_p: integration steps per maneuver (%d maneuvers).\n"
                  "While editing a trajectory holds at most %s samples, so big tables fly with fewer steps;\n"
                  "above %s samples a coarse trajectory comes first and the full one follows.%s",
                  r->trajectory->plan().maneuver_count(), fmt_count(kEditorMaxSamples).c_str(),
                  fmt_count(2 * kPreviewMaxSamples).c_str(), warnings ? "\nWarnings are listed below." : "");
    tip = t;
  } else {
    std::snprintf(line, sizeof line, "%s", ed.simulating() ? "Simulating..." : "");
  }
  ImGui::PushStyleColor(ImGuiCol_Text, colour);
  ImGui::TextUnformatted(line);
  ImGui::PopStyleColor();
  if (!tip.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tip.c_str());
}

void cell_input(Cockpit& app, Deferred& act, std::size_t r, std::size_t c, RowId id) {
  EditorSession& ed = *app.editor_pane.editor;
  TablePanelState& ui = app.editor_pane.table_ui;
  bool error = false;
  const std::string* problem = problem_at(ui, r, (long long)c, &error);
  if (problem) {
    ImGui::PushStyleColor(ImGuiCol_FrameBg, error ? kBadCell : kWarnCell);
    ImGui::PushStyleColor(ImGuiCol_FrameBgHovered, kBadCellHovered);
  }
  std::string text = ed.doc().cell_text(r, c);
  ImGui::SetNextItemWidth(-FLT_MIN);
  // A clipped item cannot take the focus: wait until the scroll brought it into view.
  if (ui.focus_pending && ui.focus_row == id && ui.focus_column == c &&
      ImGui::IsRectVisible(ImVec2(ImGui::GetContentRegionAvail().x, ImGui::GetFrameHeight()))) {
    ImGui::SetKeyboardFocusHere();
    ui.focus_pending = false;
  }
  ImGui::PushID(int(c));
  if (ImGui::InputText("##v", &text, ImGuiInputTextFlags_AutoSelectAll)) {
    act.kind = Deferred::SetCell;
    act.row = r;
    act.column = c;
    act.text = text;
  }
  if (ImGui::IsItemActivated()) ui.selected = id;
  if (ImGui::IsItemDeactivated()) ed.end_typing();
  ImGui::PopID();
  if (problem) {
    ImGui::PopStyleColor(2);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", problem->c_str());
  }
}

void row_menu(Cockpit& app, Deferred& act, std::size_t r) {
  const TableDocument& doc = app.editor_pane.editor->doc();
  if (!ImGui::BeginPopupContextItem("##rowmenu")) return;
  app.editor_pane.table_ui.selected = doc.row_id(r);
  if (ImGui::MenuItem("Insert above")) act = {Deferred::InsertRow, r};
  if (ImGui::MenuItem("Insert below")) act = {Deferred::InsertRow, r + 1};
  if (ImGui::MenuItem("Duplicate")) act = {Deferred::DuplicateRow, r};
  if (ImGui::MenuItem("Delete")) act = {Deferred::DeleteRow, r};
  ImGui::Separator();
  if (ImGui::MenuItem("Move up", nullptr, false, r > 0)) act = {Deferred::MoveRow, r, r - 1};
  if (ImGui::MenuItem("Move down", nullptr, false, r + 1 < doc.row_count())) act = {Deferred::MoveRow, r, r + 1};
  if (doc.row(r).cells.size() != doc.column_count()) {
    ImGui::Separator();
    if (ImGui::MenuItem("Fit to the header")) act = {Deferred::FitRow, r};
  }
  if (app.replay.session && r > 0 && app.editor_pane.editor->validation().ok &&
      int(r) <= app.replay.session->plan().maneuver_count()) {
    ImGui::Separator();
    if (ImGui::MenuItem("Replay from this maneuver")) {
      act.kind = Deferred::Seek;
      act.t_s = app.replay.session->maneuver_start_s(int(r));
    }
  }
  ImGui::EndPopup();
}

void header_cell(Cockpit& app, Deferred& act, std::size_t c) {
  const TableDocument& doc = app.editor_pane.editor->doc();
  TablePanelState& ui = app.editor_pane.table_ui;
  ImGui::TableSetColumnIndex(int(c) + 1);
  bool error = false;
  const std::string* problem = problem_at(ui, kHeaderRow, (long long)c, &error);
  ImGui::PushID(int(c));
  if (problem) ImGui::PushStyleColor(ImGuiCol_Text, error ? kErrorText : kWarnText);
  ImGui::TableHeader(header_label(doc, c).c_str());
  if (problem) {
    ImGui::PopStyleColor();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s\n(right-click to rename or remove)", problem->c_str());
  }
  if (ImGui::BeginPopupContextItem("##colmenu")) {
    const ColumnKind kind = doc.column_kind(c);
    const ColumnInfo& info = column_info(kind);
    if (ui.rename_column != int(c)) {
      ui.rename_column = int(c);
      ui.rename_text = doc.column_name(c);
    }
    ImGui::TextUnformatted("Column name:");
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 12);
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    const bool enter = ImGui::InputText("##name", &ui.rename_text, ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::SameLine();
    if ((ImGui::Button("Rename") || enter) && ui.rename_text != doc.column_name(c)) {
      act.kind = Deferred::RenameColumn;
      act.column = c;
      act.text = ui.rename_text;
      ImGui::CloseCurrentPopup();
    }
    if (kind == ColumnKind::Unknown) {
      // Suggest the known names the table lacks.
      for (ColumnKind k : {ColumnKind::Maneuver, ColumnKind::VHorKmh, ColumnKind::VVertKmh, ColumnKind::HeadingDeg,
                           ColumnKind::DurationMin, ColumnKind::RollDeg, ColumnKind::PitchDeg, ColumnKind::Note})
        if (!doc.find_column(k) && ImGui::MenuItem(("Rename to " + std::string(column_info(k).name)).c_str())) {
          act.kind = Deferred::RenameColumn;
          act.column = c;
          act.text = std::string(column_info(k).name);
        }
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Remove this column", nullptr, false, !info.required && doc.column_count() > 1)) {
      act.kind = Deferred::RemoveColumn;
      act.column = c;
    }
    if (info.required) ImGui::TextDisabled("%s is required", std::string(info.name).c_str());
    ImGui::EndPopup();
  } else if (ui.rename_column == int(c)) {
    ui.rename_column = -1;
  }
  ImGui::PopID();
}

void diagnostics_list(Cockpit& app, float height) {
  EditorSession& ed = *app.editor_pane.editor;
  const Validation& v = ed.validation();
  TablePanelState& ui = app.editor_pane.table_ui;
  ImGui::BeginChild("##diagnostics", ImVec2(0, height), true);
  if (v.diagnostics.empty()) ImGui::TextDisabled("No problems: the table flies as it is.");
  int i = 0;
  for (const CellDiagnostic& d : v.diagnostics) {
    const bool error = d.diagnostic.severity == Severity::Error;
    ImGui::PushStyleColor(ImGuiCol_Text, error ? kErrorText : kWarnText);
    ImGui::PushID(i++);
    if (problem_row(d.diagnostic) && d.place == ProblemPlace::Row && d.row < ed.doc().row_count()) {
      ui.selected = d.row_id;
      ui.focus_row = d.row_id;
      ui.focus_column = d.column.value_or(0);
      ui.focus_pending = d.column.has_value();
      ui.scroll_pending = true;
    }
    ImGui::PopID();
    ImGui::PopStyleColor();
  }
  ImGui::EndChild();
}

void apply(Cockpit& app, const Deferred& act) {
  EditorSession& ed = *app.editor_pane.editor;
  TablePanelState& ui = app.editor_pane.table_ui;
  const auto select = [&](std::size_t r) {
    if (r < ed.doc().row_count()) ui.selected = ed.doc().row_id(r);
  };
  switch (act.kind) {
    case Deferred::None: break;
    case Deferred::SetCell: ed.set_cell(act.row, act.column, act.text); break;
    case Deferred::InsertRow:
      if (ed.insert_row(act.row)) select(act.row);
      break;
    case Deferred::DuplicateRow:
      if (ed.duplicate_row(act.row)) select(act.row + 1);
      break;
    case Deferred::DeleteRow:
      if (ed.delete_row(act.row)) select(std::min(act.row, ed.doc().row_count() - 1));
      break;
    case Deferred::MoveRow: ed.move_row(act.row, act.to); break;  // the selection follows the row id
    case Deferred::AddColumn: ed.add_column(act.column_kind); break;
    case Deferred::RemoveColumn: ed.remove_column(act.column); break;
    case Deferred::RenameColumn: ed.rename_column(act.column, act.text); break;
    case Deferred::FitRow: ed.fit_row_to_header(act.row); break;
    case Deferred::Seek: app.replay.clock.seek(act.t_s); break;
  }
}

// The row a message is about, 40 % down the rows on view.
void scroll_to_row(std::size_t row) {
  const ImGuiStyle& st = ImGui::GetStyle();
  const float row_h = ImGui::GetFrameHeight() + 2.0f * st.CellPadding.y;
  const float frozen_h = 2.0f * (ImGui::GetTextLineHeight() + 2.0f * st.CellPadding.y);
  const float view_h = ImGui::GetWindowHeight() - frozen_h;
  ImGui::SetScrollY(std::max(0.0f, float(row) * row_h - 0.4f * view_h));
}

// The column setup and the two header rows: the names, then the units.
void table_header(Cockpit& app, Deferred& act) {
  const TableDocument& doc = app.editor_pane.editor->doc();
  const std::size_t columns = doc.column_count();
  ImGui::TableSetupScrollFreeze(1, 2);
  const float em = ImGui::GetFontSize();
  ImGui::TableSetupColumn("#", ImGuiTableColumnFlags_WidthFixed | ImGuiTableColumnFlags_NoResize, em * 2.6f);
  for (std::size_t c = 0; c < columns; ++c) {
    // As wide as the name (numbers fit in that), notes wider.
    const ColumnKind k = doc.column_kind(c);
    const float name_w = ImGui::CalcTextSize(header_label(doc, c).c_str()).x + em * 0.8f;
    const float w = k == ColumnKind::Note ? std::max(name_w, em * 12.0f) : std::max(name_w, em * 4.0f);
    ImGui::TableSetupColumn(header_label(doc, c).c_str(), ImGuiTableColumnFlags_WidthFixed, w);
  }
  ImGui::TableNextRow(ImGuiTableRowFlags_Headers);
  ImGui::TableSetColumnIndex(0);
  ImGui::TableHeader("#");
  for (std::size_t c = 0; c < columns; ++c) header_cell(app, act, c);
  ImGui::TableNextRow(ImGuiTableRowFlags_Headers);
  for (std::size_t c = 0; c < columns; ++c) {
    ImGui::TableSetColumnIndex(int(c) + 1);
    const ColumnInfo& info = column_info(doc.column_kind(c));
    ImGui::TextDisabled(
        "%s", info.unit.empty() ? (info.kind == ColumnKind::Unknown ? "?" : " ") : std::string(info.unit).c_str());
  }
}

// One row: its number (selectable, with the row menu), then its cells.
void table_row(Cockpit& app, Deferred& act, std::size_t r, int current) {
  const TableDocument& doc = app.editor_pane.editor->doc();
  TablePanelState& ui = app.editor_pane.table_ui;
  const RowId id = doc.row_id(r);
  ImGui::TableNextRow();
  if (int(r) == current && r > 0) ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg1, kCurrentRow);
  ImGui::PushID(reinterpret_cast<const void*>(static_cast<std::uintptr_t>(id)));
  ImGui::TableSetColumnIndex(0);
  bool error = false;
  const std::string* problem = problem_at(ui, r, -1, &error);
  if (problem) ImGui::PushStyleColor(ImGuiCol_Text, error ? kErrorText : kWarnText);
  char label[32];
  std::snprintf(label, sizeof label, "%s%zu", problem ? "! " : "", r);
  if (ImGui::Selectable(label, ui.selected == id,
                        ImGuiSelectableFlags_SpanAllColumns | ImGuiSelectableFlags_AllowItemOverlap,
                        ImVec2(0, ImGui::GetFrameHeight())))
    ui.selected = ui.selected == id ? 0 : id;
  if (problem) ImGui::PopStyleColor();
  // Only over the number itself: the selectable spans the row's cells too.
  if (ImGui::IsItemHovered() && (ImGui::TableGetColumnFlags(0) & ImGuiTableColumnFlags_IsHovered))
    ImGui::SetTooltip("%s%s", r == 0 ? "Row 0: the initial state\n" : "",
                      problem ? problem->c_str() : "Right-click: insert, duplicate, delete, move");
  row_menu(app, act, r);
  for (std::size_t c = 0; c < doc.column_count(); ++c) {
    ImGui::TableSetColumnIndex(int(c) + 1);
    cell_input(app, act, r, c, id);
  }
  ImGui::PopID();
}

// The table itself, table_h high; only the rows on screen are submitted.
void table_grid(Cockpit& app, Deferred& act, float table_h) {
  EditorSession& ed = *app.editor_pane.editor;
  TablePanelState& ui = app.editor_pane.table_ui;
  const TableDocument& doc = ed.doc();
  const ImGuiTableFlags flags = ImGuiTableFlags_ScrollY | ImGuiTableFlags_ScrollX | ImGuiTableFlags_RowBg |
                                ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_BordersOuter |
                                ImGuiTableFlags_Resizable | ImGuiTableFlags_SizingFixedFit;
  // A new epoch (undo, reload, row edits) drops a cell being typed in: its text is stale.
  ImGui::PushID(int(ed.epoch() & 0x7fffffff));
  if (ImGui::BeginTable("##table", int(doc.column_count()) + 1, flags, ImVec2(0, table_h))) {
    table_header(app, act);
    // The maneuver in progress, when the rows are what the panel flies.
    int current = -1;
    if (app.replay.session && ed.validation().ok)
      current = app.replay.session->trajectory->state_at(app.replay.clock.time()).maneuver;
    if (ui.scroll_pending) {
      if (const std::optional<std::size_t> row = doc.row_index(ui.focus_row)) scroll_to_row(*row);
      ui.scroll_pending = false;
    }
    ImGuiListClipper clipper;
    clipper.Begin(int(doc.row_count()));
    while (clipper.Step())
      for (int ri = clipper.DisplayStart; ri < clipper.DisplayEnd; ++ri) table_row(app, act, std::size_t(ri), current);
    ImGui::EndTable();
  }
  ImGui::PopID();
}

}  // namespace

void draw_table_tab(Cockpit& app) {
  EditorSession& ed = *app.editor_pane.editor;
  TablePanelState& ui = app.editor_pane.table_ui;
  index_problems(ed, ui);
  const TableDocument& doc = ed.doc();
  std::optional<std::size_t> sel = ui.selected ? doc.row_index(ui.selected) : std::nullopt;
  Deferred act;

  toolbar(app, act, sel);
  status_line(app);

  const float line = ImGui::GetTextLineHeightWithSpacing();
  const std::size_t n_diag = ed.validation().diagnostics.size();
  const float diag_h =
      std::clamp(float(std::max<std::size_t>(n_diag, 1)), 1.0f, 6.0f) * line + 2.0f * ImGui::GetStyle().WindowPadding.y;
  const float table_h =
      std::max(ImGui::GetContentRegionAvail().y - diag_h - ImGui::GetStyle().ItemSpacing.y, 4.0f * line);
  if (!doc.has_header() || doc.column_count() == 0) {
    ImGui::BeginChild("##empty", ImVec2(0, table_h));
    ImGui::TextWrapped(
        "This file has no header row, so there is no table to edit. Start a new "
        "flight from the template (New), or fix the file in a text editor.");
    ImGui::EndChild();
  } else {
    table_grid(app, act, table_h);
  }
  diagnostics_list(app, diag_h);
  apply(app, act);
}

}  // namespace gyropanel::window
