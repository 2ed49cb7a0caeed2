#pragma once
// The side pane right of the panel, one file per tab: the table editor (table_tab.cpp), the
// flight settings (settings_panel.cpp), the analysis views (analysis_tabs.cpp); and the
// editor's dialogs (unsaved changes, Save As, recovery, a file changed on disk).
#include <optional>
#include <string>

#include <imgui.h>

#include "gyropanel/model/diagnostic.hpp"
#include "gyropanel/window/cockpit.hpp"  // and layer_names.hpp: the render names the pane uses

namespace gyropanel::window {

// The text colours of an error and of a warning in the side pane's tabs.
inline const ImVec4 kErrorText(1.0f, 0.42f, 0.38f, 1.0f);
inline const ImVec4 kWarnText(1.0f, 0.8f, 0.3f, 1.0f);

// Draws the pane into the rectangle [min, max] of the main viewport.
void draw_side_pane(Cockpit& app, ImVec2 min, ImVec2 max);
// The splitter on the pane's left edge: dragging it changes the pane's width.
void draw_pane_splitter(Cockpit& app, ImVec2 min, ImVec2 max);
// The text of one line of the table's problem list: the severity and the message first, then
// where ("line 12, col 3 of ...tail/of/the/path.csv"), the path cut from the front so that the
// line fits width_px of the UI font (the place alone when not even the file's name fits).
std::string problem_text(const Diagnostic& d, float width_px);
// One problem as a selectable row, wrapped to the list's width when the message alone is too
// long, the whole diagnostic in its tooltip; true when clicked.
bool problem_row(const Diagnostic& d);
// The tab "Table": the maneuver-table editor over the EditorSession.
void draw_table_tab(Cockpit& app);
// The tab "Flight settings": the table's `#!` settings, edited through the EditorSession.
void draw_settings_tab(Cockpit& app);
// What the tab shows under a setting's box, marking it as the table marks a bad cell: the
// table's problems with that setting's line, named by its key and in the tab's words.
struct SettingProblem {
  std::string message;  // "kollsman_hpa: altimeter setting 2000 hPa is outside 948 .. 1050 hPa"
  bool error = false;   // else a warning
};
std::optional<SettingProblem> setting_problem(const EditorSession& ed, SettingKey key);
// A check's message with the command line's words ("--kollsman, or kollsman_hpa in the file")
// put as the tab says them ("the kollsman_hpa box").
std::string in_tab_words(const std::string& message);
// A tab of analysis views (Path, Speed, Displacement, Convergence) for the flight flown.
void draw_analysis_tab(Cockpit& app, AnalysisView view);
// The modal questions of the editor; call once per frame after the other windows.
void draw_editor_dialogs(Cockpit& app);
// File > Export's dialog (cockpit_interop.cpp).
void export_dialog(Cockpit& app);
// A recorded track, by its content (its first bytes) or else its name (.gpx, .igc, .kml,
// .acmi): a .csv is a maneuver table unless its header names latitude and longitude.
bool is_track_file(const std::string& path);
// The FILE:LINE errors that stop path's import before its fit (it is read and cleaned, not
// fitted: milliseconds), none when it can be fitted. For a track given on the command line.
std::vector<std::string> track_read_errors(const std::string& path);
// Why a table may not be saved to path: "cessna.gpx is a recorded track (GPX), not a maneuver
// table: ..." when path is a track by its content or name; "" when it may.
std::string refused_save_over_track(const std::string& path);
// Where a table fitted to a track is saved first: the track's name with .csv, beside it
// ("-table.csv" for a track that is itself a CSV of fixes).
std::string table_path_beside(const std::string& track_path);

}  // namespace gyropanel::window
