// The cockpit's own window code (cockpit_window.cpp) driven through SDL's dummy video driver,
// which needs no display: events go through SDL's queue and the very handlers and frame loop
// that `gyropanel` runs. A file dropped on the window, a display change with a new DPI, a
// resize, closing and the settings it leaves.
#include "gyropanel/window/cockpit_window.hpp"

#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <optional>
#include <string>

#include "gyropanel/session/settings.hpp"
#include "support/scoped_env.hpp"
#include "support/temp_dir.hpp"
#include "support/test_support.hpp"

namespace gyropanel::window {
namespace {

namespace fs = std::filesystem;

using render::SdlFaceCache;
using session::read_flight;
using test::ScopedEnv;

double flight_duration_s(const std::string& path) {
  std::vector<Diagnostic> diagnostics;
  const std::optional<FlightPlan> plan = read_flight(path, &diagnostics);
  EXPECT_TRUE(plan) << path;
  return plan ? plan->total_duration_s() : -1.0;
}

class CockpitWindow : public testing::Test {
 protected:
  void SetUp() override {
    for (const char* name : {"flight1.csv", "flight2.csv"}) fs::copy_file(test::flight_path(name), dir_ / name);
    app_.prefs.settings_file = (dir_ / "config" / "gyropanel" / "settings.toml").string();
    app_.replay.sim.steps_per_maneuver = 200;  // the pictures need no more; the tests stay quick
  }
  void TearDown() override {
    if (app_.display.window) close_window(app_, loop_);
    app_.editor_pane.editor.reset();
  }

  // Loads `flight` (empty: the built-in flight 1) and opens the window on the dummy driver.
  void open(const std::string& flight = "") {
    ASSERT_EQ(load_first_flight(app_, flight), 0);
    ASSERT_EQ(open_window(app_, loop_), 0) << SDL_GetError();
    ASSERT_NE(app_.display.window, nullptr);
    ASSERT_NE(app_.display.renderer, nullptr);
  }

  // Frames until done() holds, at most `limit` of them (60 a second): false if it never did.
  bool frames_until(const std::function<bool()>& done, int limit = 600) {
    for (int i = 0; i < limit; ++i) {
      run_frame(app_, loop_);
      if (done()) return true;
    }
    return false;
  }
  void frames(int n) {
    for (int i = 0; i < n; ++i) run_frame(app_, loop_);
  }

  // What SDL's X11 and Wayland back ends send when a file is dropped on the window.
  void drop(const std::string& path) {
    SDL_Event e{};
    e.type = SDL_DROPFILE;
    e.drop.file = SDL_strdup(path.c_str());  // freed by the frame loop, as SDL's own are
    e.drop.windowID = SDL_GetWindowID(app_.display.window);
    ASSERT_EQ(SDL_PushEvent(&e), 1) << SDL_GetError();
  }
  void window_event(Uint8 what) {
    SDL_Event e{};
    e.type = SDL_WINDOWEVENT;
    e.window.event = what;
    e.window.windowID = SDL_GetWindowID(app_.display.window);
    ASSERT_EQ(SDL_PushEvent(&e), 1) << SDL_GetError();
  }

  void push_key(Uint32 type, SDL_Keycode sym, Uint16 mod) {
    SDL_Event e{};
    e.type = type;
    e.key.windowID = SDL_GetWindowID(app_.display.window);
    e.key.state = type == SDL_KEYDOWN ? SDL_PRESSED : SDL_RELEASED;
    e.key.keysym.sym = sym;
    e.key.keysym.scancode = SDL_GetScancodeFromKey(sym);
    e.key.keysym.mod = mod;
    ASSERT_EQ(SDL_PushEvent(&e), 1) << SDL_GetError();
  }
  // Held down across frames, as a person presses a key.
  void key(SDL_Keycode sym, Uint16 mod = KMOD_NONE) {
    push_key(SDL_KEYDOWN, sym, mod);
    frames(2);
    push_key(SDL_KEYUP, sym, mod);
    frames(2);
  }
  // Pressed and released between two frames, as a quick tap or xdotool does it.
  void tap(SDL_Keycode sym, Uint16 mod = KMOD_NONE) {
    push_key(SDL_KEYDOWN, sym, mod);
    push_key(SDL_KEYUP, sym, mod);
    frames(3);
  }
  // Text as the keyboard's SDL_TEXTINPUT events bring it, in pieces that fit one event.
  void type(const std::string& text, bool then_a_frame = true) {
    SDL_Event e{};
    constexpr std::size_t kPiece = sizeof e.text.text - 1;  // ASCII here: never half a character
    for (std::size_t at = 0; at < text.size(); at += kPiece) {
      e.type = SDL_TEXTINPUT;
      e.text.windowID = SDL_GetWindowID(app_.display.window);
      SDL_strlcpy(e.text.text, text.substr(at, kPiece).c_str(), sizeof e.text.text);
      ASSERT_EQ(SDL_PushEvent(&e), 1) << SDL_GetError();
    }
    if (then_a_frame) frames(2);
  }

  bool flying(const std::string& name) const { return app_.replay.session && app_.replay.session->source == name; }
  std::string title() const { return SDL_GetWindowTitle(app_.display.window); }
  std::string path(const char* name) const { return (dir_ / name).string(); }

  ScopedEnv driver_{"SDL_VIDEODRIVER", "dummy"};
  ScopedEnv scale_{"GYROPANEL_UI_SCALE", "1"};
  // Recovery files of this process only: another test's must not be offered here.
  test::TempDir state_tmp_{"window-state"};
  ScopedEnv state_{"XDG_STATE_HOME", state_tmp_.path().string()};
  test::TempDir tmp_{"window"};
  fs::path dir_ = tmp_.path();
  Cockpit app_;
  FrameLoop loop_;
};

TEST_F(CockpitWindow, ADroppedTableBecomesTheFlightAndTheReplayStartsAgain) {
  open();
  frames(3);
  ASSERT_TRUE(flying("flight1.csv (built-in)"));
  app_.replay.clock.seek(600.0);
  drop(path("flight2.csv"));
  ASSERT_TRUE(frames_until([&] { return flying("flight2.csv"); }));
  EXPECT_EQ(app_.editor_pane.editor->doc().file_path(), path("flight2.csv"));
  EXPECT_NEAR(app_.replay.session->duration_s(), flight_duration_s(path("flight2.csv")), 1e-9);
  EXPECT_NE(app_.replay.session->duration_s(), flight_duration_s(path("flight1.csv")));
  EXPECT_LT(app_.replay.clock.time(), 1.0);  // a new table replays from the start
  EXPECT_NE(title().find("flight2.csv"), std::string::npos) << title();
  ASSERT_FALSE(app_.prefs.settings.recent_files.empty());
  EXPECT_EQ(app_.prefs.settings.recent_files.front(), path("flight2.csv"));
}

TEST_F(CockpitWindow, ADroppedFileThatCannotBeReadChangesNothingAndSaysWhy) {
  open();
  frames(2);
  std::ofstream(path("picture.png"), std::ios::binary) << std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16);
  drop(path("picture.png"));
  frames(2);
  EXPECT_TRUE(flying("flight1.csv (built-in)"));
  EXPECT_TRUE(app_.editor_pane.editor->is_builtin());
  EXPECT_EQ(app_.dialogs.error.title, "Cannot open " + path("picture.png"));
  ASSERT_FALSE(app_.dialogs.error.lines.empty());
  EXPECT_NE(app_.dialogs.error.lines.front().find("binary"), std::string::npos) << app_.dialogs.error.lines.front();

  drop(path("no-such-file.csv"));
  frames(2);
  EXPECT_TRUE(flying("flight1.csv (built-in)"));
  EXPECT_EQ(app_.dialogs.error.title, "Cannot open " + path("no-such-file.csv"));
}

TEST_F(CockpitWindow, ADroppedTableWithErrorsOpensInTheEditorAndThePanelKeepsItsFlight) {
  open();
  frames(2);
  std::ofstream(path("broken.csv")) << "v_hor_kmh,v_vert_kmh,heading_deg,duration_min\n0,0,0,0\n100,0,90,-2\n";
  drop(path("broken.csv"));
  frames(3);
  EXPECT_EQ(app_.editor_pane.editor->name(), "broken.csv");
  EXPECT_FALSE(app_.editor_pane.editor->has_valid_plan());
  EXPECT_TRUE(flying("flight1.csv (built-in)"));    // the last valid flight
  EXPECT_TRUE(app_.prefs.settings.show_side_pane);  // the table, with its errors, is shown
}

TEST_F(CockpitWindow, ATableWithErrorsOpenedSaysInTheTitleAndTheStatusThatThePanelFliesAnother) {
  open();
  frames(2);
  std::ofstream(path("broken.csv")) << "v_hor_kmh,v_vert_kmh,heading_deg,duration_min\n0,0,0,0\n100,0,90,-2\n";
  drop(path("broken.csv"));
  frames(3);
  const std::string note = "broken.csv is not flown (1 error); the panel flies flight1.csv (built-in)";
  EXPECT_EQ(app_.not_flown_note(), note);
  EXPECT_EQ(title(), "gyropanel - broken.csv - " + note);
  EXPECT_EQ(app_.editor_pane.status, note + ": fix the table to fly it");
  // Fixed, it flies: the three agree again.
  ASSERT_TRUE(app_.editor_pane.editor->set_cell(1, 3, "2"));
  ASSERT_TRUE(frames_until([&] { return flying("broken.csv"); }));
  frames(1);
  EXPECT_EQ(app_.not_flown_note(), "");
  EXPECT_EQ(title(), "gyropanel - broken.csv *");
}

TEST_F(CockpitWindow, SavingATableWithErrorsSaysHowManyAndWhereTheFirstIs) {
  std::ofstream(path("broken.csv")) << "v_hor_kmh,v_vert_kmh,heading_deg,duration_min\n0,0,0,0\n100,0,90,2\n";
  open(path("broken.csv"));
  frames(2);
  ASSERT_TRUE(app_.editor_pane.editor->set_cell(1, 3, "-2"));
  ASSERT_TRUE(app_.editor_pane.editor->set_cell(1, 0, "x"));
  key(SDLK_s, KMOD_LCTRL);
  EXPECT_FALSE(app_.editor_pane.editor->dirty());  // saved all the same: nothing typed is lost
  const std::string& status = app_.editor_pane.status;
  EXPECT_EQ(status.rfind("Saved broken.csv", 0), 0u) << status;
  EXPECT_NE(status.find("it has 2 errors, the first at line 3, column 1"), std::string::npos) << status;
}

TEST_F(CockpitWindow, DroppingOverUnsavedEditsAsksFirstAndKeepsThem) {
  open(path("flight1.csv"));
  frames(2);
  ASSERT_TRUE(app_.editor_pane.editor->set_cell(2, 1, "130"));
  ASSERT_TRUE(app_.editor_pane.editor->dirty());
  drop(path("flight2.csv"));
  frames(3);
  EXPECT_EQ(app_.editor_pane.editor->name(), "flight1.csv");
  EXPECT_TRUE(app_.editor_pane.editor->dirty());
  EXPECT_EQ(app_.dialogs.unsaved.pending.step, Cockpit::Step::Open);
  EXPECT_EQ(app_.dialogs.unsaved.pending.path, path("flight2.csv"));
  EXPECT_TRUE(ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId));  // the question is up
}

constexpr const char* kCessnaTrack = "tests/data/tracks/gpx_Cessna_T182T_G1000_KPVU_takeoff_2014-03-29.gpx";

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST_F(CockpitWindow, ADroppedGpxBecomesANewUnsavedFlightWithItsFixesOnThePathTab) {
  open();
  frames(2);
  const std::string track = path("cessna.gpx");
  fs::copy_file(test::source_path(kCessnaTrack), track);
  drop(track);
  ASSERT_TRUE(frames_until([&] { return flying("cessna.csv"); })) << app_.editor_pane.status;
  EXPECT_LT(app_.replay.clock.time(), 1.0);  // a new flight replays from the start
  EditorSession& ed = *app_.editor_pane.editor;
  EXPECT_FALSE(ed.has_file());  // Save is Save As
  EXPECT_TRUE(ed.dirty());
  EXPECT_EQ(ed.name(), "cessna.csv");
  EXPECT_NE(title().find("cessna.csv *"), std::string::npos) << title();
  EXPECT_GT(app_.replay.session->plan().maneuver_count(), 5);
  EXPECT_EQ(app_.replay.session->plan().settings.track,
            fs::path(track).generic_string());  // absolute: no table path yet
  EXPECT_NE(app_.editor_pane.status.find("442 fixes read (gpx)"), std::string::npos) << app_.editor_pane.status;
  EXPECT_NE(app_.editor_pane.status.find("maneuvers"), std::string::npos) << app_.editor_pane.status;
  frames(2);  // the pane brings the tab asked for to the front
  EXPECT_EQ(app_.prefs.settings.side_pane_tab, "Path");
  const std::vector<Vec3>* fixes = app_.recorded_fixes();
  ASSERT_NE(fixes, nullptr) << app_.analysis.recorded_note;
  EXPECT_EQ(fixes->size(), 442u);
  EXPECT_EQ(app_.recorded_fixes(), fixes);  // read once, not per frame
}

TEST_F(CockpitWindow, ATrackGivenOnTheCommandLineIsImportedAsWhenDropped) {
  const std::string track = path("cessna.gpx");
  fs::copy_file(test::source_path(kCessnaTrack), track);
  open(track);  // flight 1 flies while the track is fitted on the worker
  ASSERT_TRUE(frames_until([&] { return flying("cessna.csv"); })) << app_.editor_pane.status;
  frames(2);  // the pane brings the tab asked for to the front
  EXPECT_TRUE(app_.editor_pane.editor->dirty());
  EXPECT_NE(app_.editor_pane.status.find("442 fixes read"), std::string::npos) << app_.editor_pane.status;
  EXPECT_EQ(app_.prefs.settings.side_pane_tab, "Path");  // the fixes over the fitted path

  std::ofstream(path("broken.gpx")) << "<gpx><trk><trkseg>\n<trkpt lat=\"40.2\" lon=\"x\"></trkpt>\n";
  Cockpit other;
  other.prefs.settings_file = app_.prefs.settings_file;
  EXPECT_NE(load_first_flight(other, path("broken.gpx")), 0);  // the FILE:LINE errors on stderr
  other.editor_pane.editor.reset();
}

TEST_F(CockpitWindow, ABrokenGpxChangesNothingAndShowsTheLine) {
  open();
  frames(2);
  std::ofstream(path("broken.gpx")) << "<gpx><trk><trkseg>\n<trkpt lat=\"40.2\" lon=\"x\"></trkpt>\n";
  drop(path("broken.gpx"));
  ASSERT_TRUE(frames_until([&] { return !app_.dialogs.error.title.empty(); }));  // read on the worker
  frames(3);
  EXPECT_TRUE(flying("flight1.csv (built-in)"));
  EXPECT_TRUE(app_.editor_pane.editor->is_builtin());
  EXPECT_FALSE(app_.editor_pane.editor->dirty());
  EXPECT_EQ(app_.dialogs.error.title, "Cannot import " + path("broken.gpx"));
  ASSERT_FALSE(app_.dialogs.error.lines.empty());
  EXPECT_EQ(app_.dialogs.error.lines.front().rfind(path("broken.gpx") + ":2:", 0), 0u)
      << app_.dialogs.error.lines.front();
}

TEST_F(CockpitWindow, ADroppedTrackOverUnsavedEditsAsksFirst) {
  open(path("flight1.csv"));
  frames(2);
  ASSERT_TRUE(app_.editor_pane.editor->set_cell(2, 1, "130"));
  drop(test::source_path(kCessnaTrack));
  frames(3);
  EXPECT_EQ(app_.editor_pane.editor->name(), "flight1.csv");
  EXPECT_EQ(app_.dialogs.unsaved.pending.step, Cockpit::Step::Import);
  EXPECT_TRUE(ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId));
}

// File > Open, the recent list and a drop all go through the one importer: a track is never
// opened as a maneuver table (that gave 23-101 CSV errors, and Ctrl+S then wrote over it).
TEST_F(CockpitWindow, FileOpenOnAGpxImportsItAndDoesNotListItAsATable) {
  open(path("flight1.csv"));
  frames(2);
  const std::string track = path("cessna.gpx");
  fs::copy_file(test::source_path(kCessnaTrack), track);
  app_.dialogs.open.path = track;
  app_.guarded({Cockpit::Step::Open, track});  // what the Open box's Open button does
  ASSERT_TRUE(frames_until([&] { return flying("cessna.csv"); })) << app_.editor_pane.status;
  const EditorSession& ed = *app_.editor_pane.editor;
  EXPECT_FALSE(ed.has_file());
  EXPECT_TRUE(ed.has_valid_plan());
  EXPECT_TRUE(ed.validation().diagnostics.empty());  // no CSV errors: it was read as a track
  EXPECT_NE(app_.editor_pane.status.find("Imported cessna.gpx: 442 fixes read (gpx)"), std::string::npos)
      << app_.editor_pane.status;
  const std::vector<std::string>& recent = app_.prefs.settings.recent_files;
  EXPECT_EQ(std::count(recent.begin(), recent.end(), track), 0);
  EXPECT_EQ(recent.front(), path("flight1.csv"));  // the table opened before stays listed
}

TEST_F(CockpitWindow, ATrackIsKnownByItsContentWhateverItsName) {
  open(path("flight1.csv"));
  frames(2);
  const std::string track = path("recording.txt");  // a GPX under a name that says nothing
  fs::copy_file(test::source_path(kCessnaTrack), track);
  app_.guarded({Cockpit::Step::Open, track});
  ASSERT_TRUE(frames_until([&] { return flying("recording.csv"); })) << app_.editor_pane.status;
  EXPECT_NE(app_.editor_pane.status.find("(gpx)"), std::string::npos) << app_.editor_pane.status;

  // A CSV of fixes is a track; a maneuver table named .gpx would be one too (by its name),
  // but a table under a .csv name with the table's header is a table.
  std::ofstream(path("fixes.csv")) << "time,lat,lon,alt\n2026-05-01T09:30:00Z,47.0,8.0,500\n"
                                      "2026-05-01T09:30:10Z,47.001,8.0,510\n2026-05-01T09:30:20Z,47.002,8.0,520\n";
  app_.run({Cockpit::Step::Open, path("fixes.csv")});  // the import is unsaved: as Discard runs it
  ASSERT_TRUE(frames_until([&] { return flying("fixes-table.csv"); })) << app_.editor_pane.status;
  app_.run({Cockpit::Step::Open, path("flight1.csv")});
  ASSERT_TRUE(frames_until([&] { return flying("flight1.csv"); }));
  EXPECT_TRUE(app_.editor_pane.editor->has_file());
}

TEST_F(CockpitWindow, ATrackOnTheRecentListIsImportedAndTakenOffIt) {
  const std::string track = path("cessna.gpx");
  fs::copy_file(test::source_path(kCessnaTrack), track);
  open(path("flight1.csv"));
  frames(2);
  // As a version before this one left it: the track opened as a table, listed first.
  app_.prefs.settings.recent_files.insert(app_.prefs.settings.recent_files.begin(), track);
  app_.guarded({Cockpit::Step::Open, app_.prefs.settings.recent_files.front()});  // Open recent's item
  ASSERT_TRUE(frames_until([&] { return flying("cessna.csv"); })) << app_.editor_pane.status;
  EXPECT_FALSE(app_.editor_pane.editor->has_file());
  EXPECT_EQ(app_.prefs.settings.recent_files, std::vector<std::string>{path("flight1.csv")});
}

TEST_F(CockpitWindow, ADroppedIgcUnderAnotherNameIsImportedByItsRecords) {
  open(path("flight1.csv"));
  frames(2);
  ASSERT_TRUE(app_.export_flight(path("out.igc"))) << app_.dialogs.export_box.error;
  fs::rename(path("out.igc"), path("logger-file"));
  drop(path("logger-file"));
  ASSERT_TRUE(frames_until([&] { return flying("logger-file.csv"); })) << app_.editor_pane.status;
  EXPECT_NE(app_.editor_pane.status.find("(igc)"), std::string::npos) << app_.editor_pane.status;
  EXPECT_FALSE(app_.editor_pane.editor->has_file());
}

TEST_F(CockpitWindow, AnImportIsSavedAsANewCsvBesideTheTrackNeverOverIt) {
  const std::string track = path("cessna.gpx");
  fs::copy_file(test::source_path(kCessnaTrack), track);
  const std::string recording = file_text(track);
  open(track);
  ASSERT_TRUE(frames_until([&] { return flying("cessna.csv"); })) << app_.editor_pane.status;
  app_.save();  // no file yet: Save asks where, beside the track
  frames(3);
  EXPECT_EQ(app_.dialogs.save_as.path, path("cessna.csv"));
  app_.dialogs.key_escape = true;
  frames(3);

  EXPECT_FALSE(app_.save_as(track));
  EXPECT_NE(app_.dialogs.save_as.error.find("cessna.gpx is a recorded track (GPX)"), std::string::npos)
      << app_.dialogs.save_as.error;
  EXPECT_FALSE(app_.save_as(path("other.kml")));  // a track's name, even for a file not there
  EXPECT_FALSE(fs::exists(path("other.kml")));
  EXPECT_EQ(file_text(track), recording);
  ASSERT_TRUE(app_.save_as(path("cessna.csv"))) << app_.dialogs.save_as.error;
  EXPECT_EQ(file_text(track), recording);
  EXPECT_EQ(app_.prefs.settings.recent_files.front(), path("cessna.csv"));  // the table, not the track
}

TEST_F(CockpitWindow, ATrackOpenedAsATableBeforeIsNotSavedOverByCtrlS) {
  const std::string track = path("cessna.gpx");
  fs::copy_file(test::source_path(kCessnaTrack), track);
  const std::string recording = file_text(track);
  open();
  frames(2);
  // What an older version did (or a recovery file of one restores): the track as a table.
  ASSERT_TRUE(app_.editor_pane.editor->open(track).ok);
  ASSERT_TRUE(app_.editor_pane.editor->insert_row(1));  // an edit: Ctrl+S would write it
  EXPECT_FALSE(app_.save());
  EXPECT_EQ(app_.dialogs.error.title, "Cannot save cessna.gpx");
  ASSERT_EQ(app_.dialogs.error.lines.size(), 1u);
  EXPECT_NE(app_.dialogs.error.lines[0].find("not a maneuver table"), std::string::npos);
  EXPECT_EQ(file_text(track), recording);
}

TEST_F(CockpitWindow, ATrackSettingThatCannotBeReadDrawsNoDotsAndSaysWhy) {
  std::ofstream(path("lost.csv")) << "#! track = gone.gpx\n" << file_text(path("flight1.csv"));
  open(path("lost.csv"));
  frames(2);
  EXPECT_EQ(app_.recorded_fixes(), nullptr);
  EXPECT_NE(app_.analysis.recorded_note.find("gone.gpx"), std::string::npos) << app_.analysis.recorded_note;
}

TEST_F(CockpitWindow, ExportWritesTheFlightAsReplayedInTheFormatOfTheExtension) {
  open(path("flight1.csv"));
  frames(2);
  ASSERT_TRUE(app_.export_flight(path("out.gpx"))) << app_.dialogs.export_box.error;
  const std::string gpx = file_text(path("out.gpx"));
  EXPECT_EQ(gpx.rfind("<?xml", 0), 0u);
  EXPECT_NE(gpx.find("<trkpt"), std::string::npos);
  EXPECT_NE(app_.editor_pane.status.find("Exported flight1.csv"), std::string::npos) << app_.editor_pane.status;
  ASSERT_TRUE(app_.export_flight(path("out.KML")));
  EXPECT_NE(file_text(path("out.KML")).find("<kml"), std::string::npos);
  for (const char* name : {"out.igc", "out.acmi"}) EXPECT_TRUE(app_.export_flight(path(name))) << name;
  EXPECT_EQ(file_text(path("out.igc")).rfind("A", 0), 0u);  // IGC starts with its A record

  EXPECT_FALSE(app_.export_flight(path("out.csv")));  // the command line's
  EXPECT_NE(app_.dialogs.export_box.error.find("gyropanel export"), std::string::npos);
  EXPECT_FALSE(app_.export_flight(path("out.txt")));
  EXPECT_FALSE(fs::exists(path("out.csv")));
  EXPECT_FALSE(fs::exists(path("out.txt")));
  EXPECT_FALSE(app_.export_flight(path("no-such-folder/out.gpx")));
  EXPECT_FALSE(app_.dialogs.export_box.error.empty());
}

TEST_F(CockpitWindow, TheOpenBoxHoldsLastTimesTextSelectedSoTypingReplacesIt) {
  open();
  frames(2);
  for (const char* name : {"flight2.csv", "flight1.csv"}) {
    key(SDLK_o, KMOD_LCTRL);
    ASSERT_TRUE(ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId));
    type(path(name));
    EXPECT_EQ(app_.dialogs.open.path, path(name));
    key(SDLK_RETURN);
    ASSERT_TRUE(frames_until([&] { return flying(name); }));
  }
}

TEST_F(CockpitWindow, TheSaveAsBoxHoldsLastTimesTextSelectedSoTypingReplacesIt) {
  open();
  frames(2);
  for (const char* typed : {"first.csv", "second.csv"}) {
    key(SDLK_s, KMOD_LCTRL | KMOD_LSHIFT);
    ASSERT_TRUE(ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId));
    type(typed);
    EXPECT_EQ(app_.dialogs.save_as.path, typed);
    key(SDLK_ESCAPE);
    ASSERT_FALSE(ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId));
  }
}

TEST_F(CockpitWindow, TheOpenBoxCompletesWithTabAndOpensWithEnter) {
  open();
  frames(2);
  key(SDLK_o, KMOD_LCTRL);
  ASSERT_TRUE(ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId));
  type((dir_ / "fli").string());
  key(SDLK_TAB);
  EXPECT_EQ(app_.dialogs.open.path, (dir_ / "flight").string());  // the common part of flight1/flight2
  EXPECT_EQ(app_.dialogs.open.completion.candidates.size(), 2u);
  type("2.csv");
  key(SDLK_RETURN);
  ASSERT_TRUE(frames_until([&] { return flying("flight2.csv"); }));
  EXPECT_FALSE(ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId));
}

TEST_F(CockpitWindow, QuickTapsReachTheOpenBoxAsWell) {
  open();
  frames(2);
  tap(SDLK_o, KMOD_LCTRL);
  ASSERT_TRUE(ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId));
  type((dir_ / "fli").string());
  tap(SDLK_TAB);
  EXPECT_EQ(app_.dialogs.open.path, (dir_ / "flight").string());
  type("2.csv");
  tap(SDLK_RETURN);
  ASSERT_TRUE(frames_until([&] { return flying("flight2.csv"); }));
}

TEST_F(CockpitWindow, TheLastLetterAndEnterInOneFrameOpenTheWholePath) {
  open();
  frames(2);
  tap(SDLK_o, KMOD_LCTRL);
  type((dir_ / "flight2.cs").string());
  type("v", false);  // typed fast: the letter and Enter reach the same frame
  tap(SDLK_RETURN);
  EXPECT_EQ(app_.dialogs.open.path, (dir_ / "flight2.csv").string());
  EXPECT_TRUE(frames_until([&] { return flying("flight2.csv"); }));
}

TEST_F(CockpitWindow, AJumpToAManeuverShowsThatManeuver) {
  open();
  frames(2);
  key(SDLK_SPACE);  // paused: the time stays where the jump put it
  ASSERT_FALSE(app_.replay.clock.playing());
  for (int n : {4, 2, 7}) {
    key(SDLK_0 + n);
    EXPECT_DOUBLE_EQ(app_.replay.clock.time(), app_.replay.session->maneuver_start_s(n)) << n;
    EXPECT_EQ(gauges::panel_data_at(*app_.replay.session->trajectory, app_.replay.clock.time()).clock.maneuver, n);
  }
}

TEST_F(CockpitWindow, ADisplayChangeWithANewDpiRedrawsTheFacesOnceAtTheNewScale) {
  open();
  frames(3);
  render::SdlFaceCache& cache = app_.display.painter->cache();
  const std::size_t faces = cache.size();
  ASSERT_GE(faces, 12u);  // every instrument of the panel
  const std::uint64_t drawn = cache.renders();
  frames(3);
  EXPECT_EQ(cache.renders(), drawn);  // steady frames copy the faces
  const float padding = ImGui::GetStyle().WindowPadding.x;

  window_event(SDL_WINDOWEVENT_DISPLAY_CHANGED);  // moved to a display of the same DPI
  frames(2);
  EXPECT_EQ(cache.renders(), drawn);
  EXPECT_FLOAT_EQ(app_.display.ui_scale, 1.0f);

  ScopedEnv hidpi("GYROPANEL_UI_SCALE", "2");  // the DPI the new display reports
  window_event(SDL_WINDOWEVENT_DISPLAY_CHANGED);
  frames(1);
  EXPECT_FLOAT_EQ(app_.display.ui_scale, 2.0f);
  EXPECT_FLOAT_EQ(app_.display.ui_px(), 30.0f);
  EXPECT_FLOAT_EQ(ImGui::GetStyle().WindowPadding.x, 2.0f * padding);
  EXPECT_GE(cache.renders(), drawn + faces);  // every face drawn again, with the new fonts
  const std::uint64_t redrawn = cache.renders();
  frames(3);
  EXPECT_EQ(cache.renders(), redrawn);  // and cached again
}

TEST_F(CockpitWindow, AResizeRedrawsTheFacesOnce) {
  open();
  frames(3);
  render::SdlFaceCache& cache = app_.display.painter->cache();
  const std::uint64_t drawn = cache.renders();
  SDL_SetWindowSize(app_.display.window, 900, 640);
  frames(2);
  int w = 0, h = 0;
  SDL_GetRendererOutputSize(app_.display.renderer, &w, &h);
  ASSERT_EQ(w, 900);
  ASSERT_EQ(h, 640);
  EXPECT_GT(cache.renders(), drawn);
  const std::uint64_t redrawn = cache.renders();
  frames(3);
  EXPECT_EQ(cache.renders(), redrawn);
}

TEST_F(CockpitWindow, MinimisedItDrawsNothing) {
  open();
  frames(2);
  const long long drawn = loop_.frames;
  window_event(SDL_WINDOWEVENT_MINIMIZED);
  frames(3);
  EXPECT_TRUE(loop_.minimized);
  EXPECT_EQ(loop_.frames, drawn);
  window_event(SDL_WINDOWEVENT_RESTORED);
  // An event pushed after SDL's last pump is seen one poll later (its poll sentinel).
  frames(3);
  EXPECT_FALSE(loop_.minimized);
  EXPECT_GE(loop_.frames, drawn + 2);
}

TEST_F(CockpitWindow, ClosingTheWindowQuitsAndRemembersItsSize) {
  open();
  frames(2);
  SDL_SetWindowSize(app_.display.window, 1000, 700);
  frames(1);
  window_event(SDL_WINDOWEVENT_CLOSE);
  frames(1);
  EXPECT_TRUE(app_.quit);
  close_window(app_, loop_);
  const Settings saved = load_settings(app_.prefs.settings_file);
  EXPECT_EQ(saved.window_width, 1000);
  EXPECT_EQ(saved.window_height, 700);
}

}  // namespace
}  // namespace gyropanel::window
