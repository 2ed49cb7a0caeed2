#include <gtest/gtest.h>

#include <SDL.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "gyropanel/session/flight_session.hpp"
#include "gyropanel/session/path_completion.hpp"
#include "gyropanel/session/settings.hpp"
#include "gyropanel/window/keys.hpp"
#include "gyropanel/window/path_box.hpp"
#include "support/temp_dir.hpp"

namespace gyropanel::window {
namespace {

namespace fs = std::filesystem;

// The settings file, path completion and time parsing are the session's.
using namespace gyropanel::session;

TEST(Keys, EachReplayKeyMapsToItsAction) {
  EXPECT_EQ(key_action(SDLK_SPACE, 0).action, Action::TogglePlay);
  EXPECT_EQ(key_action(SDLK_LEFT, 0).action, Action::StepBack);
  EXPECT_EQ(key_action(SDLK_RIGHT, 0).action, Action::StepForward);
  EXPECT_EQ(key_action(SDLK_LEFT, KMOD_LSHIFT).action, Action::Back10s);
  EXPECT_EQ(key_action(SDLK_RIGHT, KMOD_RSHIFT).action, Action::Forward10s);
  EXPECT_EQ(key_action(SDLK_HOME, 0).action, Action::Home);
  EXPECT_EQ(key_action(SDLK_END, 0).action, Action::End);
  EXPECT_EQ(key_action(SDLK_KP_PLUS, 0).action, Action::Faster);
  EXPECT_EQ(key_action(SDLK_EQUALS, KMOD_SHIFT).action, Action::Faster);
  EXPECT_EQ(key_action(SDLK_MINUS, 0).action, Action::Slower);
  EXPECT_EQ(key_action(SDLK_f, 0).action, Action::Fullscreen);
  EXPECT_EQ(key_action(SDLK_ESCAPE, 0).action, Action::Quit);
  EXPECT_EQ(key_action(SDLK_q, KMOD_LCTRL).action, Action::Quit);
  EXPECT_EQ(key_action(SDLK_q, 0).action, Action::None);
  EXPECT_EQ(key_action(SDLK_F1, 0).action, Action::Help);
  EXPECT_EQ(key_action(SDLK_SLASH, KMOD_SHIFT).action, Action::Help);
  for (int n = 1; n <= 9; ++n) {
    const KeyAction a = key_action(SDLK_1 + n - 1, 0);
    EXPECT_EQ(a.action, Action::JumpManeuver);
    EXPECT_EQ(a.maneuver, n);
  }
  EXPECT_EQ(key_action(SDLK_0, 0).action, Action::None);
  EXPECT_FALSE(shortcut_help().empty());
}

TEST(Keys, EditorShortcutsMapToTheirActionsAndOnlySomeActWhileTyping) {
  EXPECT_EQ(key_action(SDLK_z, KMOD_LCTRL).action, Action::Undo);
  EXPECT_EQ(key_action(SDLK_z, KMOD_LCTRL | KMOD_LSHIFT).action, Action::Redo);
  EXPECT_EQ(key_action(SDLK_y, KMOD_RCTRL).action, Action::Redo);
  EXPECT_EQ(key_action(SDLK_s, KMOD_LCTRL).action, Action::Save);
  EXPECT_EQ(key_action(SDLK_s, KMOD_LCTRL | KMOD_RSHIFT).action, Action::SaveAs);
  EXPECT_EQ(key_action(SDLK_n, KMOD_LCTRL).action, Action::NewFlight);
  EXPECT_EQ(key_action(SDLK_e, KMOD_LCTRL).action, Action::TogglePane);
  EXPECT_EQ(key_action(SDLK_e, 0).action, Action::TogglePane);
  EXPECT_EQ(key_action(SDLK_z, 0).action, Action::None);
  EXPECT_EQ(key_action(SDLK_s, 0).action, Action::None);
  // In a cell, letters, digits, Space, Esc and Ctrl+Z belong to the text.
  EXPECT_TRUE(acts_while_typing(SDLK_s, KMOD_LCTRL));
  EXPECT_TRUE(acts_while_typing(SDLK_s, KMOD_LCTRL | KMOD_LSHIFT));
  EXPECT_TRUE(acts_while_typing(SDLK_q, KMOD_LCTRL));
  for (int key : {int(SDLK_e), int(SDLK_u), int(SDLK_1), int(SDLK_SPACE), int(SDLK_ESCAPE), int(SDLK_LEFT)})
    EXPECT_FALSE(acts_while_typing(key, 0)) << key;
  EXPECT_FALSE(acts_while_typing(SDLK_z, KMOD_LCTRL));
  EXPECT_FALSE(acts_while_typing(SDLK_e, KMOD_LCTRL));
}

TEST(SettingsText, SidePaneIsRemembered) {
  Settings s;
  s.show_side_pane = true;
  s.side_pane_width = 640;
  s.side_pane_tab = "Path";
  const Settings back = settings_from_text(settings_to_text(s));
  EXPECT_TRUE(back.show_side_pane);
  EXPECT_EQ(back.side_pane_width, 640);
  EXPECT_EQ(back.side_pane_tab, "Path");
  EXPECT_FALSE(settings_from_text("").show_side_pane);
}

class TempDir : public ::testing::Test {
 protected:
  test::TempDir tmp_{"test"};
  std::string dir_ = tmp_.path().string();
};

using SettingsFile = TempDir;

TEST_F(SettingsFile, RoundTripsAndIsWrittenAtomically) {
  Settings s;
  s.window_width = 1600;
  s.window_height = 900;
  s.units = "si";
  s.show_controls = false;
  s.loop = true;
  s.speed = 8;
  add_recent_file(s, "/data/a.csv");
  add_recent_file(s, "/data/b.csv");
  add_recent_file(s, "/data/a.csv");  // moves to the front, no duplicate
  const std::string path = dir_ + "/nested/gyropanel/settings.ini";
  std::string error;
  ASSERT_TRUE(save_settings(path, s, &error)) << error;
  const Settings r = load_settings(path);
  EXPECT_EQ(r.window_width, 1600);
  EXPECT_EQ(r.window_height, 900);
  EXPECT_EQ(r.units, "si");
  EXPECT_FALSE(r.show_controls);
  EXPECT_TRUE(r.loop);
  EXPECT_DOUBLE_EQ(r.speed, 8);
  ASSERT_EQ(r.recent_files.size(), 2u);
  EXPECT_EQ(r.recent_files[0], "/data/a.csv");
  // No temporary file is left next to it.
  int files = 0;
  for (const auto& e : fs::directory_iterator(fs::path(path).parent_path())) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1);
}

TEST_F(SettingsFile, BadValuesFallBackToDefaults) {
  const Settings s = settings_from_text("window_width=12\nunits=metric\nspeed=abc\nnonsense\nrecent=\n");
  EXPECT_EQ(s.window_width, Settings{}.window_width);
  EXPECT_EQ(s.units, "aviation");
  EXPECT_DOUBLE_EQ(s.speed, 1.0);
  EXPECT_TRUE(s.recent_files.empty());
  EXPECT_EQ(load_settings(dir_ + "/missing.ini").window_width, 1280);
}

TEST_F(SettingsFile, RecentListIsBounded) {
  Settings s;
  for (int i = 0; i < 30; ++i) add_recent_file(s, "/f" + std::to_string(i) + ".csv");
  EXPECT_EQ(s.recent_files.size(), kMaxRecentFiles);
  EXPECT_EQ(s.recent_files.front(), "/f29.csv");
}

TEST(SettingsPath, FollowsXdgConfigHome) {
  const char* old_xdg = std::getenv("XDG_CONFIG_HOME");
  const std::string saved = old_xdg ? old_xdg : "";
  setenv("XDG_CONFIG_HOME", "/somewhere/config", 1);
  EXPECT_EQ(settings_path(), "/somewhere/config/gyropanel/settings.ini");
  setenv("XDG_CONFIG_HOME", "relative/ignored", 1);  // the spec says: absolute only
  EXPECT_EQ(config_dir(), std::string(std::getenv("HOME")) + "/.config/gyropanel");
  if (old_xdg)
    setenv("XDG_CONFIG_HOME", saved.c_str(), 1);
  else
    unsetenv("XDG_CONFIG_HOME");
}

using Completion = TempDir;

TEST_F(Completion, CompletesCsvFilesAndDirectories) {
  fs::create_directories(dir_ + "/flights");
  std::ofstream(dir_ + "/flight1.csv") << "x";
  std::ofstream(dir_ + "/flight2.csv") << "x";
  std::ofstream(dir_ + "/notes.txt") << "x";
  auto c = complete_path(dir_ + "/fl");
  EXPECT_EQ(c.completed, dir_ + "/flight");  // the common prefix
  EXPECT_EQ(c.candidates.size(), 3u);        // flight1.csv, flight2.csv, flights/
  c = complete_path(dir_ + "/flight1");
  EXPECT_EQ(c.completed, dir_ + "/flight1.csv");
  c = complete_path(dir_ + "/no");
  EXPECT_TRUE(c.candidates.empty());  // .txt files are not offered
  EXPECT_EQ(c.completed, dir_ + "/no");
}

TEST_F(Completion, TheOpenBoxAlsoOffersTracksAndTheSaveBoxTablesOnly) {
  for (const char* name : {"cessna.csv", "cessna.GPX", "cessna.igc", "cessna.kml", "cessna.txt.acmi", "cessna.txt"})
    std::ofstream(dir_ + "/" + name) << "x";
  auto c = complete_path(dir_ + "/ces", kOpenFileTypes);
  EXPECT_EQ(c.candidates,
            (std::vector<std::string>{"cessna.GPX", "cessna.csv", "cessna.igc", "cessna.kml", "cessna.txt.acmi"}));
  c = complete_path(dir_ + "/ces", kTableFileTypes);
  EXPECT_EQ(c.candidates, std::vector<std::string>{"cessna.csv"});
  EXPECT_EQ(c.completed, dir_ + "/cessna.csv");
  c = complete_path(dir_ + "/ces", kExportFileTypes);
  EXPECT_EQ(c.candidates.size(), 4u);  // not the table, nor the .txt
}

TEST(TimeParsing, ReadsSecondsAndMinutesSecondsAndRefusesTheRest) {
  EXPECT_DOUBLE_EQ(*parse_time("90"), 90.0);
  EXPECT_DOUBLE_EQ(*parse_time("12.5"), 12.5);
  EXPECT_DOUBLE_EQ(*parse_time("1:30"), 90.0);
  EXPECT_DOUBLE_EQ(*parse_time("01:30.5"), 90.5);
  EXPECT_DOUBLE_EQ(*parse_time("1:02:03"), 3723.0);
  for (const char* bad : {"", "abc", "-5", "1:75", "1.5:00", "1::2", "nan", "1:2:3:4", "5s"})
    EXPECT_FALSE(parse_time(bad)) << bad;
  EXPECT_EQ(*parse_size("1280x800"), std::make_pair(1280, 800));
  for (const char* bad : {"1280", "x800", "10x10", "1280x800x3", "ax b", "99999x10"})
    EXPECT_FALSE(parse_size(bad)) << bad;
  const auto f = parse_frames("0:600:2.5");
  ASSERT_TRUE(f);
  EXPECT_DOUBLE_EQ(f->step_s, 2.5);
  for (const char* bad : {"0:10", "10:0:1", "0:10:0", "a:b:c"}) EXPECT_FALSE(parse_frames(bad)) << bad;
}

}  // namespace
}  // namespace gyropanel::window
