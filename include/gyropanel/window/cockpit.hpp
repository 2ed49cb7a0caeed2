#pragma once
// The cockpit window's state, shared by the event loop (cockpit.cpp) and the widgets
// (cockpit_ui.cpp).
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gyropanel/window/editor_panel.hpp"
#include "gyropanel/session/editor_session.hpp"
#include "gyropanel/session/flight_session.hpp"
#include "gyropanel/model/kinematics.hpp"
#include "gyropanel/window/keys.hpp"
#include "gyropanel/render/panel_painter.hpp"
#include "gyropanel/session/path_completion.hpp"
#include "gyropanel/session/replay_clock.hpp"
#include "gyropanel/session/settings.hpp"

struct SDL_Window;
struct SDL_Renderer;

namespace gyropanel::app {

struct Cockpit {
  SDL_Window* window = nullptr;
  SDL_Renderer* renderer = nullptr;
  std::unique_ptr<PanelPainter> painter;

  Settings settings;
  std::string settings_file;
  std::string aircraft_path;  // --aircraft, empty for the built-in profile
  SimOptions sim;

  std::optional<FlightSession> session;  // what the panel flies: the last valid table
  ReplayClock clock;
  std::unique_ptr<EditorSession> editor;  // the open table
  TablePanelState table_ui;
  std::string pane_tab_request;  // a tab of the side pane to bring to the front
  AnalysisPaneState analysis;    // the view tabs' zoom, camera, convergence study
  bool software_renderer = true; // SDL's software renderer: views drawn with crisp lines
  gauges::UnitSystem units = gauges::UnitSystem::Aviation;

  float ui_scale = 1.0f;
  bool quit = false;
  bool fullscreen = false;
  bool show_help = false;
  bool open_dialog_requested = false;
  std::string open_path;  // the Open box's text
  Completion completion;
  bool error_requested = false;
  std::string error_title;
  std::vector<std::string> error_lines;

  // What waits for "Save / Discard / Cancel" when it would drop unsaved edits.
  enum class Step { None, Quit, Open, OpenBuiltin, New };
  struct Pending {
    Pending() = default;
    Pending(Step s, std::string p = {}, bool r = true) : step(s), path(std::move(p)), remember(r) {}
    Step step = Step::None;
    std::string path;
    bool remember = true;
  };
  Pending unsaved_pending;   // the question being asked
  bool unsaved_prompt_requested = false;
  bool save_as_requested = false;
  std::string save_as_path;  // the Save As box's text
  std::string save_as_confirm;  // a path that exists: the second Save replaces it
  std::string save_as_error;    // why the last Save As failed, shown in the dialog
  Pending after_save_as;     // what Save As was asked for (Save in the prompt, no file yet)
  std::vector<RecoveryEntry> recovery_offers;  // from a crashed session, asked at start
  bool disk_prompt_open = false;
  std::string status;        // a line under the table ("Saved flight.csv")
  double status_until = 0;   // ImGui time
  std::string shown_title;   // the window title as last set
  bool signalled = false;
  // Esc / Enter pressed while a dialog is open, seen by the dialogs this frame (a key
  // pressed and released between two frames never shows in ImGui 1.86's key state).
  // Each press answers one dialog, and never the one it just opened.
  bool key_escape = false, key_enter = false;
  bool escape_pressed();
  bool enter_pressed();    // SIGTERM/SIGINT: quit without asking, edits to the recovery file

  // Loads a flight table (or a built-in one: builtin = true) into the editor; its
  // trajectory arrives from the background simulation and restarts the replay at 0. A file
  // that cannot be read keeps the current table and says why; a table with errors opens in
  // the editor while the panel keeps the previous flight.
  bool open_flight(const std::string& path, bool remember = true, bool builtin = false);
  // Runs p now, or asks first when the table has unsaved edits.
  void guarded(Pending p);
  void run(const Pending& p);
  void request_quit() { guarded({Step::Quit}); }
  // Ctrl+S: saves, or asks for a file (the built-in or a new flight); then runs `then`.
  bool save() { return save(Pending()); }
  bool save(const Pending& then);
  bool save_as(const std::string& path);
  void undo();
  void redo();
  void set_status(std::string text);
  // Every frame before drawing: recovery file, the watch, new trajectories, the title.
  void update_editor();
  // Swaps in a new trajectory from the background simulation.
  void adopt(SimResult&& r);
  void apply(KeyAction a);
  void toggle_fullscreen();
  void set_units(gauges::UnitSystem u);

  float ui_px() const { return std::round(15.0f * ui_scale); }
  // Heights of the menu bar and of the replay bar (0 when hidden), known before the frame.
  float menu_height() const;
  float controls_height() const;
  // Width of the side pane and its splitter for a window ww wide (0 when hidden).
  float side_pane_width(float ww) const;

  // The widgets: menu bar, replay bar, side pane, help overlay, dialogs.
  void draw_ui();
};

}  // namespace gyropanel::app
