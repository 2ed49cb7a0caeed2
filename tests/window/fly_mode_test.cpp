// The window's fly mode through SDL's dummy video driver: P flies from the replay's time, the
// flight keys move the controls, the panel shows the flight's instruments, and P again opens
// what was flown as a new unsaved table.
#include "gyropanel/window/fly_mode.hpp"

#include <gtest/gtest.h>

#include <SDL.h>

#include "gyropanel/window/cockpit_window.hpp"
#include "support/scoped_env.hpp"
#include "support/temp_dir.hpp"

namespace gyropanel::window {
namespace {

using test::ScopedEnv;

TEST(FlightKeys, AreFlightGearsDefaults) {
  using session::FlyKey;
  EXPECT_EQ(flight_key(SDLK_LEFT), FlyKey::AileronLeft);
  EXPECT_EQ(flight_key(SDLK_KP_4), FlyKey::AileronLeft);
  EXPECT_EQ(flight_key(SDLK_RIGHT), FlyKey::AileronRight);
  EXPECT_EQ(flight_key(SDLK_KP_6), FlyKey::AileronRight);
  EXPECT_EQ(flight_key(SDLK_UP), FlyKey::ElevatorDown);  // up is nose down
  EXPECT_EQ(flight_key(SDLK_KP_8), FlyKey::ElevatorDown);
  EXPECT_EQ(flight_key(SDLK_DOWN), FlyKey::ElevatorUp);
  EXPECT_EQ(flight_key(SDLK_KP_2), FlyKey::ElevatorUp);
  EXPECT_EQ(flight_key(SDLK_PAGEUP), FlyKey::ThrottleUp);
  EXPECT_EQ(flight_key(SDLK_KP_9), FlyKey::ThrottleUp);
  EXPECT_EQ(flight_key(SDLK_PAGEDOWN), FlyKey::ThrottleDown);
  EXPECT_EQ(flight_key(SDLK_KP_3), FlyKey::ThrottleDown);
  EXPECT_EQ(flight_key(SDLK_KP_5), FlyKey::Centre);
  EXPECT_EQ(flight_key(SDLK_SPACE), std::nullopt);
}

class FlyMode : public testing::Test {
 protected:
  void SetUp() override {
    app_.prefs.settings_file = (tmp_.path() / "config" / "settings.toml").string();
    app_.replay.sim.steps_per_maneuver = 200;
    ASSERT_EQ(load_first_flight(app_, ""), 0);
    ASSERT_EQ(open_window(app_, loop_), 0) << SDL_GetError();
    frames(2);
    app_.replay.clock.pause();
    app_.replay.clock.seek(600.0);  // in the air
    frames(1);
  }
  void TearDown() override {
    if (app_.display.window) close_window(app_, loop_);
    app_.editor_pane.editor.reset();
  }
  void frames(int n) {
    for (int i = 0; i < n; ++i) run_frame(app_, loop_);
  }
  void key(SDL_Keycode sym, Uint16 mod = KMOD_NONE) {
    for (Uint32 type : {Uint32(SDL_KEYDOWN), Uint32(SDL_KEYUP)}) {
      SDL_Event e{};
      e.type = type;
      e.key.windowID = SDL_GetWindowID(app_.display.window);
      e.key.state = type == SDL_KEYDOWN ? SDL_PRESSED : SDL_RELEASED;
      e.key.keysym.sym = sym;
      e.key.keysym.scancode = SDL_GetScancodeFromKey(sym);
      e.key.keysym.mod = mod;
      ASSERT_EQ(SDL_PushEvent(&e), 1) << SDL_GetError();
      frames(2);
    }
  }

  ScopedEnv driver_{"SDL_VIDEODRIVER", "dummy"};
  ScopedEnv scale_{"GYROPANEL_UI_SCALE", "1"};
  test::TempDir state_tmp_{"fly-state"};
  ScopedEnv state_{"XDG_STATE_HOME", state_tmp_.path().string()};
  test::TempDir tmp_{"fly-window"};
  Cockpit app_;
  FrameLoop loop_;
};

TEST_F(FlyMode, PFliesTheKeysFlyAndPAgainOpensTheFlightAsANewTable) {
  key(SDLK_p);
  ASSERT_TRUE(app_.fly.active());
  EXPECT_EQ(app_.fly.session->start_offset_s(), 600.0);
  const double time_before = app_.replay.clock.time();
  for (int i = 0; i < 4; ++i) key(SDLK_RIGHT);
  EXPECT_DOUBLE_EQ(app_.fly.session->controls().aileron, 0.2);  // flying, not stepping the replay
  EXPECT_EQ(app_.replay.clock.time(), time_before);
  key(SDLK_KP_5);
  EXPECT_EQ(app_.fly.session->controls().aileron, 0.0);
  frames(60);
  EXPECT_GT(app_.fly.session->flight_time_s(), 0.0);
  EXPECT_NEAR(fly_panel_data(app_).readings.t_s, 600.0 + app_.fly.session->flight_time_s(), 0.06);
  key(SDLK_p);
  EXPECT_FALSE(app_.fly.active());
  EXPECT_FALSE(app_.editor_pane.editor->has_file());  // a new table: Save is Save As
  EXPECT_EQ(app_.editor_pane.editor->name(), "flown.csv");
}

TEST_F(FlyMode, DoesNotStartWhileTheTableHasUnsavedEdits) {
  key(SDLK_p);
  ASSERT_TRUE(app_.fly.active());
  key(SDLK_p);  // the flown table: new and unsaved
  ASSERT_FALSE(app_.fly.active());
  ASSERT_TRUE(app_.editor_pane.editor->dirty());
  const std::string before = app_.editor_pane.editor->name();
  key(SDLK_p);
  EXPECT_FALSE(app_.fly.active());
  EXPECT_EQ(app_.editor_pane.editor->name(), before);
}

TEST_F(FlyMode, OutsideFlyModeTheArrowsStillStepTheReplay) {
  const double before = app_.replay.clock.time();
  key(SDLK_RIGHT);
  EXPECT_GT(app_.replay.clock.time(), before);
}

}  // namespace
}  // namespace gyropanel::window
