// A track imported in the window runs on a worker thread (Cockpit::importing) while frames go
// on: the glider's fit takes seconds, and the window keeps drawing and replaying the flight on
// show. Driven through SDL's dummy video driver and the very frame loop `gyropanel` runs; no
// sleeps: the tests run frames, or wait on the job with a bound, until what they check holds.
#include <SDL.h>
#include <gtest/gtest.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "gyropanel/window/cockpit_window.hpp"
#include "support/scoped_env.hpp"
#include "support/temp_dir.hpp"
#include "support/test_support.hpp"

namespace gyropanel::window {
namespace {

namespace fs = std::filesystem;

using test::ScopedEnv;

constexpr const char* kGliderTrack = "tests/data/tracks/igc_glider_Discus2c_C-GCFP_Florida_2019-02-17.igc";
constexpr const char* kSecondDropTrack = "tests/data/tracks/gpx_Cessna_T182T_G1000_KPVU_takeoff_2014-03-29.gpx";
constexpr int kFrameLimit = 60 * 600;  // ten minutes of frames at 60 a second: a bound, not a timing

class TrackImportWindow : public testing::Test {
 protected:
  void SetUp() override {
    fs::copy_file(test::flight_path("flight1.csv"), dir_ / "flight1.csv");
    fs::copy_file(test::source_path(kGliderTrack), dir_ / "glider.igc");
    app_.prefs.settings_file = (dir_ / "config" / "gyropanel" / "settings.toml").string();
    app_.replay.sim.steps_per_maneuver = 200;
  }
  void TearDown() override {
    if (app_.display.window) close_window(app_, loop_);
    app_.editor_pane.editor.reset();
  }

  void open(const std::string& flight = "") {
    ASSERT_EQ(load_first_flight(app_, flight), 0);
    ASSERT_EQ(open_window(app_, loop_), 0) << SDL_GetError();
  }
  bool frames_until(const std::function<bool()>& done, int limit = kFrameLimit) {
    for (int i = 0; i < limit; ++i) {
      run_frame(app_, loop_);
      if (done()) return true;
    }
    return false;
  }
  void frames(int n) {
    for (int i = 0; i < n; ++i) run_frame(app_, loop_);
  }
  void drop(const std::string& path) {
    SDL_Event e{};
    e.type = SDL_DROPFILE;
    e.drop.file = SDL_strdup(path.c_str());  // freed by the frame loop, as SDL's own are
    e.drop.windowID = SDL_GetWindowID(app_.display.window);
    ASSERT_EQ(SDL_PushEvent(&e), 1) << SDL_GetError();
  }
  // The drop taken by a frame and the fit started on the worker.
  void drop_and_start(const std::string& path) {
    drop(path);
    ASSERT_TRUE(frames_until([&] { return app_.importing.job.running(); }, 10));
  }
  bool importing() const { return app_.importing.job.running(); }
  bool flying(const std::string& name) const { return app_.replay.session && app_.replay.session->source == name; }
  const std::string& status() const { return app_.editor_pane.status; }
  std::string path(const char* name) const { return (dir_ / name).string(); }

  ScopedEnv driver_{"SDL_VIDEODRIVER", "dummy"};
  ScopedEnv scale_{"GYROPANEL_UI_SCALE", "1"};
  test::TempDir state_tmp_{"import-window-state"};
  ScopedEnv state_{"XDG_STATE_HOME", state_tmp_.path().string()};
  test::TempDir tmp_{"import-window"};
  fs::path dir_ = tmp_.path();
  Cockpit app_;
  FrameLoop loop_;
};

TEST_F(TrackImportWindow, FramesGoOnAndTheReplayRunsWhileTheGliderIsFittedThenItsTableOpens) {
  open();
  frames(2);
  drop_and_start(path("glider.igc"));
  EXPECT_EQ(status().rfind("Importing glider.igc... ", 0), 0u) << status();
  const long long frames_at_start = loop_.frames;
  const double replay_at_start_s = app_.replay.clock.time();
  double worst_frame_ms = 0, replay_before_result_s = 0;
  long long frames_before_result = 0;
  ASSERT_TRUE(frames_until([&] {
    if (!importing()) return true;
    worst_frame_ms = std::max(worst_frame_ms, loop_.frame_ms);
    frames_before_result = loop_.frames - frames_at_start;
    replay_before_result_s = app_.replay.clock.time();
    return false;
  }));
  // Several seconds of fit: at 60 frames a second that is hundreds of frames; a fit on the
  // frame thread would give none. The longest frame is reported, not asserted (a timing).
  RecordProperty("frames_while_importing", std::to_string(frames_before_result));
  RecordProperty("worst_frame_ms_while_importing", std::to_string(worst_frame_ms));
  EXPECT_GT(frames_before_result, 30);
  EXPECT_GT(replay_before_result_s, replay_at_start_s);  // flight 1 went on replaying
  ASSERT_TRUE(frames_until([&] { return flying("glider.csv"); })) << status();
  EXPECT_EQ(status().rfind("Imported glider.igc: 2470 fixes read (igc)", 0), 0u) << status();
  EXPECT_TRUE(app_.editor_pane.editor->dirty());  // new and unsaved, as before
  EXPECT_FALSE(app_.editor_pane.editor->has_file());
  frames(2);
  EXPECT_EQ(app_.prefs.settings.side_pane_tab, "Path");
}

TEST_F(TrackImportWindow, ASecondImportWhileOneRunsIsRefusedAndSaysSo) {
  open();
  frames(2);
  drop_and_start(path("glider.igc"));
  fs::copy_file(test::source_path(kSecondDropTrack), path("cessna.gpx"));
  drop(path("cessna.gpx"));
  frames(2);
  ASSERT_TRUE(importing());
  EXPECT_EQ(app_.importing.job.path(), path("glider.igc"));  // the first goes on
  EXPECT_NE(status().find("Still importing glider.igc: cessna.gpx is not imported"), std::string::npos) << status();
  app_.stop_import();  // the test need not wait for the glider
  ASSERT_TRUE(frames_until([&] { return !importing(); }));
  EXPECT_TRUE(flying("flight1.csv (built-in)"));
  EXPECT_EQ(status(), "The import of glider.igc was stopped");
}

TEST_F(TrackImportWindow, ClosingTheWindowDuringAnImportStopsTheFit) {
  open();
  frames(2);
  drop_and_start(path("glider.igc"));
  SDL_Event e{};
  e.type = SDL_WINDOWEVENT;
  e.window.event = SDL_WINDOWEVENT_CLOSE;
  e.window.windowID = SDL_GetWindowID(app_.display.window);
  ASSERT_EQ(SDL_PushEvent(&e), 1) << SDL_GetError();
  frames(1);
  ASSERT_TRUE(app_.quit);  // flight 1 has no edits: no question
  // The fit saw its stop flag: the job ends with Cancelled, not with the glider's table (the
  // bound is generous; a fit that ignored the flag would end with a table, and fail below).
  ASSERT_TRUE(app_.importing.job.wait(std::chrono::minutes(5)));
  app_.update_import();
  EXPECT_EQ(status(), "The import of glider.igc was stopped");
  EXPECT_TRUE(flying("flight1.csv (built-in)"));
}

TEST_F(TrackImportWindow, AnEditMadeWhileTheImportRunsIsNotDroppedWithoutTheQuestion) {
  open(path("flight1.csv"));
  frames(2);
  drop_and_start(path("glider.igc"));
  ASSERT_TRUE(app_.editor_pane.editor->set_cell(2, 1, "130"));  // while the fit runs
  ASSERT_TRUE(frames_until([&] { return !importing(); }));
  frames(3);
  EXPECT_EQ(app_.editor_pane.editor->name(), "flight1.csv");  // the edit is still there
  EXPECT_TRUE(app_.editor_pane.editor->dirty());
  EXPECT_EQ(app_.dialogs.unsaved.pending.step, Cockpit::Step::ApplyImport);
  EXPECT_EQ(app_.dialogs.unsaved.pending.path, path("glider.igc"));
  EXPECT_EQ(status().rfind("glider.igc is fitted: its table opens once the edits", 0), 0u) << status();
  EXPECT_TRUE(ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId));
  app_.run(app_.dialogs.unsaved.pending);  // what Discard does
  ASSERT_TRUE(frames_until([&] { return flying("glider.csv"); })) << status();
  EXPECT_EQ(status().rfind("Imported glider.igc: 2470 fixes read (igc)", 0), 0u) << status();
}

TEST_F(TrackImportWindow, ATrackThatCannotBeReadShowsItsFileLineErrorAndChangesNothing) {
  open();
  frames(2);
  std::ofstream(path("broken.igc")) << "AXXX001\nHFDTE170219\nB1200004730000N00800000EA0050000500\nBnonsense\n";
  drop(path("broken.igc"));
  ASSERT_TRUE(frames_until([&] { return !app_.dialogs.error.title.empty(); }));
  EXPECT_EQ(app_.dialogs.error.title, "Cannot import " + path("broken.igc"));
  ASSERT_FALSE(app_.dialogs.error.lines.empty());
  EXPECT_EQ(app_.dialogs.error.lines.front().rfind(path("broken.igc") + ":4:", 0), 0u)
      << app_.dialogs.error.lines.front();
  EXPECT_TRUE(flying("flight1.csv (built-in)"));
  EXPECT_FALSE(app_.editor_pane.editor->dirty());
  EXPECT_FALSE(importing());
}

}  // namespace
}  // namespace gyropanel::window
