#pragma once
// The cockpit window's state in named parts: the display, the preferences, the replay, the
// editor pane, the analysis pane and the dialogs, each with the operations that change it.
// Cockpit holds the parts and the operations that need several of them (opening, saving).
#include <array>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "gyropanel/model/kinematics.hpp"
#include "gyropanel/render/panel_painter.hpp"
#include "gyropanel/session/editor_session.hpp"
#include "gyropanel/session/flight_session.hpp"
#include "gyropanel/session/instrument_recompute.hpp"
#include "gyropanel/session/lesson_authoring.hpp"
#include "gyropanel/session/lesson_results.hpp"
#include "gyropanel/session/lesson_run.hpp"
#include "gyropanel/session/path_completion.hpp"
#include "gyropanel/session/replay_clock.hpp"
#include "gyropanel/session/settings.hpp"
#include "gyropanel/window/fly_mode.hpp"
#include "gyropanel/window/keys.hpp"
#include "gyropanel/window/layer_names.hpp"
#include "gyropanel/window/pane_states.hpp"
#include "gyropanel/window/track_import_job.hpp"

struct SDL_Window;
struct SDL_Renderer;

namespace gyropanel::window {

// The SDL window and what paints into it.
struct Display {
  SDL_Window* window = nullptr;
  SDL_Renderer* renderer = nullptr;
  std::unique_ptr<render::PanelPainter> painter;
  bool software_renderer = true;  // SDL's software renderer: views drawn with crisp lines
  float ui_scale = 1.0f;
  bool fullscreen = false;
  std::string shown_title;           // the window title as last set
  gauges::PanelLayout panel_layout;  // the panel as last painted: where the knobs are

  float ui_px() const { return std::round(15.0f * ui_scale); }
  void toggle_fullscreen();
  void set_title(const std::string& title);  // only when it changed
};

// What is kept between runs ($XDG_CONFIG_HOME/gyropanel/), and the units shown.
struct Preferences {
  Settings settings;
  std::string settings_file;
  gauges::UnitSystem units = gauges::UnitSystem::Aviation;
};

// The flight on the panel and its replay.
struct Replay {
  std::string aircraft_path;  // --aircraft, empty for the built-in profile
  SimOptions sim;
  InstrumentSetup instruments;           // --instruments and the environment options, for every table opened
  std::optional<FlightSession> session;  // what the panel flies: the last valid table
  ReplayClock clock;
  // After a knob the real instruments are recomputed off the UI thread; the panel shows the
  // instruments it has until the new ones are ready (cockpit_knobs.cpp).
  session::InstrumentRecompute recompute;
  // Heading indicator knob turns that read the dial while a recompute was on its way: each is
  // resolved against the instruments it brings, in order, as a synchronous turn would be.
  struct HeadingTurn {
    double t_s = 0.0;
    int notches = 0;  // 0: set to the compass (H)
  };
  std::vector<HeadingTurn> heading_turns;
  std::thread::id instruments_stepped_on;  // the thread that recomputed the panel's instruments last
  double slowest_recompute_ms = 0.0;       // the longest of those recomputes, on that thread

  // Swaps in a new trajectory from the background simulation; a new table plays from 0.
  void adopt(SimResult&& r, const std::string& flight_name);
  // The pilot's actions as the pilot has left them: those being recomputed, else the panel's.
  const std::vector<PilotAction>& pilot_actions() const;
};

// The table editor in the side pane.
struct EditorPane {
  std::unique_ptr<EditorSession> editor;  // the open table
  TablePanelState table_ui;
  SettingsPanelState settings_ui;
  std::string status;       // a line under the table ("Saved flight.csv")
  double status_until = 0;  // ImGui time

  void set_status(std::string text);
};

// The modal dialogs: what each one is asked with and waits for.
struct Dialogs {
  // What waits for "Save / Discard / Cancel" when it would drop unsaved edits.
  // ApplyImport: the table a finished import fitted (Cockpit::importing.ready), after edits
  // made while it ran.
  enum class Step { None, Quit, Open, OpenBuiltin, New, Import, ApplyImport };
  struct Pending {
    Pending() = default;
    Pending(Step s, std::string p = {}, bool r = true) : step(s), path(std::move(p)), remember(r) {}
    Step step = Step::None;
    std::string path;
    bool remember = true;
  };
  struct OpenBox {
    bool requested = false;
    std::string path;  // the box's text
    Completion completion;
  };
  struct ErrorBox {
    bool requested = false;
    std::string title;
    std::vector<std::string> lines;
  };
  struct UnsavedPrompt {
    bool requested = false;
    Pending pending;  // the question being asked
  };
  struct SaveAsBox {
    bool requested = false;
    std::string path;     // the box's text
    std::string confirm;  // a path that exists: the second Save replaces it
    std::string error;    // why the last Save As failed, shown in the dialog
    Pending then;         // what Save As was asked for (Save in the prompt, no file yet)
  };

  struct ExportBox {
    bool requested = false;
    std::string path;     // the box's text; its extension is the format
    std::string confirm;  // a path that exists: the second Export replaces it
    std::string error;    // why the last Export failed, shown in the dialog
  };

  bool show_help = false;
  OpenBox open;
  ErrorBox error;
  UnsavedPrompt unsaved;
  SaveAsBox save_as;
  ExportBox export_box;
  std::vector<RecoveryEntry> recovery_offers;  // from a crashed session, asked at start
  bool disk_prompt_open = false;
  // Esc / Enter pressed while a dialog is open, seen by the dialogs this frame (a key
  // pressed and released between two frames never shows in ImGui 1.86's key state).
  // Each press answers one dialog, and never the one it just opened.
  bool key_escape = false, key_enter = false;

  bool escape_pressed();
  bool enter_pressed();
  void show_error(std::string title, std::vector<std::string> lines);
};

// A lesson being taken (cockpit_lesson.cpp, over session::LessonRun), and what the instructor
// and the trainee set on any replay: covers (partial panel) and the digital read-outs.
struct LessonPane {
  std::optional<session::LessonRun> run;
  std::optional<FlightSession> before;  // the flight the panel flew before the lesson
  session::LessonEdits edits;           // the instructor's added questions, for Ctrl+Z
  std::chrono::steady_clock::time_point started;
  std::optional<std::size_t> asking;  // the question shown
  std::string number_text;            // a reading's answer as typed
  std::string answer_error;           // why the typed answer was not taken
  int vertical = -1, bank = -1;       // an attitude answer's words chosen so far
  bool focus_answer = false;          // a new question: its number box takes the keys
  ImVec2 box_size{0, 0};              // the question box as last drawn
  bool debrief = false;
  std::optional<std::size_t> reviewing;  // debrief: the question whose moment the panel shows
  std::string result_path;               // where the result was written ("" until it is)
  std::string result_json;               // the result, waiting for a place when it could not be written
  struct SaveBox {
    bool requested = false;
    std::string path, error;
    Completion completion;
  } save_box;
  // Instructor > Add question here: the dialog's fields (cockpit_lesson_author.cpp).
  struct AuthorBox {
    bool requested = false;            // open the dialog at the next frame
    bool shown = false;                // the dialog is up: the question box waits behind it
    double at_s = 0.0;                 // the replay's time it was asked at, to a tenth of a second
    int kind = 0;                      // a lesson::QuestionKind
    int instrument = 0;                // in askable_instruments()
    std::string when, points;          // as typed: predict's time (m:ss or seconds); any kind's points
    std::string ask, explain;          // choice: ask is the question
    std::vector<std::string> choices;  // choice
    int right = 0;                     // choice: the right one, 1-based; 0 = none marked
    std::string error;                 // why the question was refused or not written
    std::string added;                 // once it is in: the confirmation with its answer key
  } author;
  std::optional<session::RecentResult> shown_result;  // Lessons > Recent results: the one shown
  std::vector<session::RecentResult> recent;          // read at start and after each result
  bool recent_read = false;
  // Instructor > Cover and a right-click on a dial, in any replay (indexed by InstrumentId).
  std::array<bool, gauges::kInstrumentCount> covers{};
  bool readouts = true;  // View > Read-outs, outside lessons

  // The question asked is answered: its box closes and the replay goes on.
  void clear_answer_box();
};

struct Cockpit {
  using Step = Dialogs::Step;
  using Pending = Dialogs::Pending;

  Display display;
  Preferences prefs;
  Replay replay;
  EditorPane editor_pane;
  AnalysisPaneState analysis;  // the view tabs' zoom, camera, convergence study
  Dialogs dialogs;
  LessonPane lesson_pane;
  FlyMode fly;                   // the fly mode (fly_mode.hpp)
  std::string pane_tab_request;  // a tab of the side pane to bring to the front
  // A track import on its worker thread (cockpit_interop.cpp): one at a time, its table opened
  // on the frame thread by update_import().
  struct Importing {
    TrackImportJob job;
    std::optional<TrackImportDone> ready;  // done after new edits: waits for the unsaved question
    std::uint64_t revision = 0;            // the table's revision when the import started
    long shown_s = -1;                     // the seconds the status line says
  } importing;
  bool quit = false;
  bool signalled = false;  // SIGTERM/SIGINT: quit without asking, edits to the recovery file

  // Loads a flight table (or a built-in one: builtin = true) into the editor; its
  // trajectory arrives from the background simulation and restarts the replay at 0. A file
  // that cannot be read keeps the current table and says why; a table with errors opens in
  // the editor while the panel keeps the previous flight.
  bool open_flight(const std::string& path, bool remember = true, bool builtin = false);
  // "broken.csv is not flown (2 errors); the panel flies flight1.csv (built-in)" while the
  // table open has errors and has never flown, so the panel still shows the flight before it;
  // "" otherwise. The title, the menu bar and the panel say it.
  std::string not_flown_note() const;
  // Runs p now, or asks first when the table has unsaved edits.
  void guarded(Pending p);
  void run(const Pending& p);
  void request_quit() { guarded({Step::Quit}); }
  // Ctrl+S: saves, or asks for a file (the built-in or a new flight); then runs `then`.
  bool save() { return save(Pending()); }
  bool save(const Pending& then);
  bool save_as(const std::string& path);
  // File > Export: the flight as replayed (its trajectory, instruments and settings with the
  // command line's override) as KML, GPX, IGC or ACMI by path's extension, written
  // atomically (cockpit_interop.cpp). False, with the reason in dialogs.export_box.error.
  bool export_flight(const std::string& path);
  // A recorded track (GPX, IGC, KML, ACMI) fitted to a new, unsaved table whose `#! track`
  // is the track's absolute path; a track that cannot be read changes nothing and says why.
  // The fit runs on a worker thread (importing.job) while frames go on: this starts it (false
  // when the file is not a track, or another import runs: the status line says so) and
  // update_import() opens the table when it is done.
  bool import_track(const std::string& path);
  // Every frame: "Importing NAME… N s" while the import runs, then its table opened (asking
  // first when the table was edited meanwhile), or its errors in the dialog.
  void update_import();
  // The table of a finished import opened as a new, unsaved flight, or its errors shown.
  bool apply_import(TrackImportDone done);
  // The window closes: the running import stops at its next check.
  void stop_import() { importing.job.cancel(); }
  // The Path tab's dots: the flight's recorded track in its frame, read once per track and
  // origin; nullptr when it has none or it cannot be read (analysis.recorded_note says why).
  const std::vector<Vec3>* recorded_fixes();
  void undo();
  void redo();
  // Every frame before drawing: recovery file, the watch, new trajectories, the title.
  void update_editor();
  // Every frame: the instruments recomputed after a knob onto the panel once they are ready.
  void update_instruments();
  // A simulation put new instruments on the panel: a recompute for the old ones is dropped,
  // and the knobs of an edited table carry over.
  void instruments_replaced(bool same_table);
  void apply(KeyAction a);
  // The pilot's knobs and the instructor's failures, at the replay's time (cockpit_knobs.cpp).
  // A knob is a PilotAction for the live instruments and every later simulation.
  void turn_kollsman(int notches);  // 1 hPa a notch, kept within 948 ... 1050 hPa
  void toggle_attitude_cage();
  void set_heading_indicator_to_compass();
  void turn_heading_indicator(int notches);  // 1 degree a notch
  void toggle_instrument_mode();             // real / ideal; simulates again
  void fail_now(FailureKind kind);           // a `#! fail = NAME@T` line: saved, undoable
  void clear_failures();                     // every `#! fail` line removed, undoable
  // A mouse wheel turned `notches` (+ away from the user) at window point (x, y): the knob of
  // the dial there turns. False when no dial with a knob is there.
  bool wheel_at(float x, float y, int notches);

  // The faces carry the units, so the painter's cache is emptied.
  void set_units(gauges::UnitSystem u);

  // Heights of the menu bar and of the replay bar (0 when hidden), known before the frame.
  float menu_height() const;
  float controls_height() const;
  // Width of the side pane and its splitter for a window ww wide (0 when hidden).
  float side_pane_width(float ww) const;

  // Lessons (cockpit_lesson.cpp). Opens the lesson at path: its flight flies with its settings,
  // failures, covers and read-outs off, and the replay pauses at each question. A lesson that
  // cannot be read changes nothing and says why (FILE:LINE:COL).
  bool open_lesson(const std::string& path);
  void close_lesson();  // back to the flight flown before it
  // Every frame after the clock moved: the replay held at the unanswered question, the
  // question due asked, the debrief and the result file at the end.
  void update_lesson();
  // The answer to the question asked; false (and the box says why) when it is not one.
  bool answer_question(lesson::GivenAnswer given);
  // The debrief: the panel at question i's moment, uncovered, with read-outs.
  void review_question(std::size_t i);
  // Writes the result to path (the box's "another place"); false with the reason in the box.
  bool save_result_to(const std::string& path);
  // Instructor > Add question here: the replay paused and the dialog opened for a question of
  // `kind` at the replay's time.
  void ask_for_question(lesson::QuestionKind kind);
  // q appended to the lesson's file as a [[question]], the lesson read again with it (the
  // answers given kept) and the dialog's confirmation set; false with the reasons in the
  // dialog (the file then as it was).
  bool add_question_here(const session::NewQuestion& q);
  bool undo_lesson_edit();
  // Instructor > Cover, and a right-click at window point (x, y) on a dial: covered or uncovered.
  void toggle_cover(gauges::InstrumentId id);
  bool cover_at(float x, float y);
  // The panel's data at the replay's time, with the lesson's covers and read-outs, the
  // instructor's covers and View > Read-outs.
  gauges::PanelData panel_data();
  // "The knobs stay as the lesson set them" (on the status line) while a lesson is taken.
  bool knobs_held_by_lesson();

  // The widgets: menu bar, replay bar, side pane, help overlay, dialogs.
  void draw_ui();
};

}  // namespace gyropanel::window
