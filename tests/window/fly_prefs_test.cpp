// View > Gamepad...: the gamepad preferences in the window, through SDL's dummy video driver and
// its virtual joystick. The dialog shows the device's axis raw and shaped; a dead zone or an
// inversion changed there shapes the next frame's value, the flight's controls follow, and the
// preferences are written to settings.ini at once.
#include "gyropanel/window/fly_prefs.hpp"

#include <gtest/gtest.h>

#include <SDL.h>

#include <fstream>
#include <sstream>

#include "gyropanel/window/cockpit_window.hpp"
#include "support/scoped_env.hpp"
#include "support/temp_dir.hpp"
#include "support/test_support.hpp"

namespace gyropanel::window {
namespace {

using test::ScopedEnv;

class GamepadPrefsWindow : public testing::Test {
 protected:
  void SetUp() override {
    settings_file_ = tmp_.path() / "config" / "settings.ini";
    app_.prefs.settings_file = settings_file_.string();
    app_.replay.sim.steps_per_maneuver = 200;
    ASSERT_EQ(load_first_flight(app_, ""), 0);
    ASSERT_EQ(open_window(app_, loop_), 0) << SDL_GetError();
    frames(2);
    app_.replay.clock.pause();
    app_.replay.clock.seek(600.0);  // in the air
    open_gamepad_prefs(app_);       // what View > Gamepad... does
    frames(1);
  }
  void TearDown() override {
    if (index_ >= 0) SDL_JoystickDetachVirtual(index_);
    if (app_.display.window) close_window(app_, loop_);
    app_.editor_pane.editor.reset();
  }
  void frames(int n) {
    for (int i = 0; i < n; ++i) run_frame(app_, loop_);
  }
  void attach(SDL_JoystickType type, int axes) {
    index_ = SDL_JoystickAttachVirtual(type, axes, 4, 0);
    ASSERT_GE(index_, 0) << SDL_GetError();
    frames(2);  // the device's event reaches the gamepad
    handle_ = SDL_JoystickFromInstanceID(SDL_JoystickGetDeviceInstanceID(index_));
    ASSERT_NE(handle_, nullptr);
  }
  void set_axis(int axis, Sint16 value) {
    ASSERT_EQ(SDL_JoystickSetVirtualAxis(handle_, axis, value), 0) << SDL_GetError();
    frames(2);
  }
  const GamepadAxisView& shown(GamepadAxisId id) const { return app_.fly.prefs.shown.axes[std::size_t(id)]; }

  ScopedEnv driver_{"SDL_VIDEODRIVER", "dummy"};
  // The dummy driver's window never has the focus, and SDL drops a stick's motion while the
  // window it would go to is in the background unless told not to.
  ScopedEnv background_{"SDL_JOYSTICK_ALLOW_BACKGROUND_EVENTS", "1"};
  ScopedEnv scale_{"GYROPANEL_UI_SCALE", "1"};
  test::TempDir state_tmp_{"gamepad-prefs-state"};
  ScopedEnv state_{"XDG_STATE_HOME", state_tmp_.path().string()};
  test::TempDir tmp_{"gamepad-prefs-window"};
  std::filesystem::path settings_file_;
  Cockpit app_;
  FrameLoop loop_;
  int index_ = -1;
  SDL_Joystick* handle_ = nullptr;
};

TEST_F(GamepadPrefsWindow, WithoutADeviceItSaysNoGamepadIsConnected) {
  EXPECT_TRUE(app_.fly.prefs.open);
  EXPECT_FALSE(app_.fly.prefs.shown.connected);
}

TEST_F(GamepadPrefsWindow, ADeadZoneOrAnInversionSetChangesTheShapedValueAtOnceAndIsSaved) {
  attach(SDL_JOYSTICK_TYPE_GAMECONTROLLER, SDL_CONTROLLER_AXIS_MAX);
  ASSERT_TRUE(app_.fly.prefs.shown.connected);
  EXPECT_TRUE(app_.fly.prefs.shown.game_controller);
  set_axis(SDL_CONTROLLER_AXIS_LEFTX, 16384);  // half right
  const double raw = 16384.0 / 32767.0;
  EXPECT_DOUBLE_EQ(shown(GamepadAxisId::Aileron).raw, raw);
  EXPECT_DOUBLE_EQ(shown(GamepadAxisId::Aileron).shaped, (raw - 0.1) / 0.9);  // the default dead zone
  set_gamepad_axis(app_, GamepadAxisId::Aileron, {0.3, false, 0.0});          // the slider moved
  frames(1);
  EXPECT_DOUBLE_EQ(shown(GamepadAxisId::Aileron).shaped, (raw - 0.3) / 0.7);
  set_gamepad_axis(app_, GamepadAxisId::Aileron, {0.3, true, 0.0});  // the box ticked
  ASSERT_TRUE(save_gamepad_prefs(app_));
  frames(1);
  EXPECT_DOUBLE_EQ(shown(GamepadAxisId::Aileron).shaped, -(raw - 0.3) / 0.7);
  EXPECT_DOUBLE_EQ(shown(GamepadAxisId::Aileron).raw, raw);
  EXPECT_NE(test::read_bytes(settings_file_).find("gamepad_aileron=0.3,1,0\n"), std::string::npos);
  // Out of range is held to what settings.ini takes.
  set_gamepad_axis(app_, GamepadAxisId::Elevator, {2.0, false, -1.0});
  EXPECT_EQ(app_.prefs.settings.gamepad_elevator, (AxisShape{0.95, false, 0.0}));
}

TEST_F(GamepadPrefsWindow, TheFlightTakesTheShapeOfTheMoment) {
  attach(SDL_JOYSTICK_TYPE_FLIGHT_STICK, 4);
  EXPECT_FALSE(app_.fly.prefs.shown.game_controller);  // a raw joystick
  start_flying(app_, false);
  ASSERT_TRUE(app_.fly.active());
  frames(1);  // the stick at rest read once: only a change flies
  set_axis(0, 16384);
  const double raw = 16384.0 / 32767.0;
  EXPECT_DOUBLE_EQ(app_.fly.session->controls().aileron, (raw - 0.1) / 0.9);
  set_gamepad_axis(app_, GamepadAxisId::Aileron, {0.2, true, 0.0});
  frames(1);
  EXPECT_DOUBLE_EQ(app_.fly.session->controls().aileron, -(raw - 0.2) / 0.8);
}

TEST_F(GamepadPrefsWindow, ResetPutsTheDefaultsBackAndSavesThem) {
  set_gamepad_axis(app_, GamepadAxisId::Throttle, {0.5, true, 1.0});
  ASSERT_TRUE(reset_gamepad_prefs(app_));
  EXPECT_EQ(app_.prefs.settings.gamepad_throttle, session::Settings{}.gamepad_throttle);
  const session::Settings back = session::load_settings(settings_file_.string());
  EXPECT_EQ(back.gamepad_throttle, session::Settings{}.gamepad_throttle);
  EXPECT_EQ(back.gamepad_aileron, session::Settings{}.gamepad_aileron);
}

TEST_F(GamepadPrefsWindow, ASaveThatFailsSaysWhyAndKeepsTheChange) {
  app_.prefs.settings_file = (tmp_.path() / "missing" / "x" / "settings.ini").string();
  std::ofstream(tmp_.path() / "missing") << "a file, not a folder";
  set_gamepad_axis(app_, GamepadAxisId::Aileron, {0.2, false, 0.0});
  EXPECT_FALSE(save_gamepad_prefs(app_));
  EXPECT_NE(app_.fly.prefs.error.find("Not saved"), std::string::npos);
  EXPECT_EQ(app_.prefs.settings.gamepad_aileron.dead_zone, 0.2);
}

}  // namespace
}  // namespace gyropanel::window
