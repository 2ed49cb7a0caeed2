// Fly mode's gamepad: the axis shaping, and SDL's virtual joystick (a game controller and a raw
// stick) plugged in, moved and pulled out.
#include "gyropanel/window/fly_gamepad.hpp"

#include <gtest/gtest.h>

#include <SDL.h>

#include "support/scoped_env.hpp"

namespace gyropanel::window {
namespace {

TEST(AxisShape, DeadZoneRescaleExpoAndInversion) {
  const AxisShape linear{0.1, false, 0.0};
  EXPECT_EQ(shape_axis(0.05, linear), 0.0);
  EXPECT_EQ(shape_axis(-0.1, linear), 0.0);
  EXPECT_DOUBLE_EQ(shape_axis(0.55, linear), 0.5);
  EXPECT_DOUBLE_EQ(shape_axis(1.0, linear), 1.0);
  EXPECT_DOUBLE_EQ(shape_axis(-1.0, linear), -1.0);
  const AxisShape cubic{0.0, false, 1.0};
  EXPECT_DOUBLE_EQ(shape_axis(0.5, cubic), 0.125);
  EXPECT_DOUBLE_EQ(shape_axis(-0.5, cubic), -0.125);
  const AxisShape inverted{0.0, true, 0.5};
  EXPECT_DOUBLE_EQ(shape_axis(0.5, inverted), -(0.25 + 0.0625));
  // All three: |0.6| - 0.2 over 0.8 is 0.5; half linear, half cubic: 0.25 + 0.0625.
  const AxisShape all{0.2, true, 0.5};
  EXPECT_DOUBLE_EQ(shape_axis(-0.6, all), 0.3125);
  EXPECT_DOUBLE_EQ(shape_axis(0.6, all), -0.3125);
  EXPECT_EQ(shape_axis(0.2, all), 0.0);          // the dead zone's edge
  EXPECT_DOUBLE_EQ(shape_axis(1.5, all), -1.0);  // beyond the stop: the stop
}

TEST(GamepadPrefs, TheDialogsHundredthsComeBackExactlyFromTheSettings) {
  session::Settings s;
  s.gamepad_aileron = {0.15, true, 0.35};
  s.gamepad_elevator = {0.95, false, 1.0};
  s.gamepad_throttle = {0.0, true, 0.01};
  const std::string text = session::settings_to_text(s);
  EXPECT_NE(text.find("gamepad_aileron=0.15,1,0.35\n"), std::string::npos);
  const session::Settings back = session::settings_from_text(text);
  EXPECT_EQ(back.gamepad_aileron, s.gamepad_aileron);
  EXPECT_EQ(back.gamepad_elevator, s.gamepad_elevator);
  EXPECT_EQ(back.gamepad_throttle, s.gamepad_throttle);
  EXPECT_EQ(gamepad_prefs_of(back).aileron, s.gamepad_aileron);
}

TEST(GamepadPrefs, AreKeptInTheSettingsAndBadValuesAreSkipped) {
  session::Settings s;
  EXPECT_EQ(s.gamepad_aileron, (AxisShape{0.1, false, 0.0}));  // FlightGear's dead band
  s.gamepad_elevator = {0.2, true, 0.5};
  s.gamepad_throttle = {0.05, false, 1.0};
  const session::Settings back = session::settings_from_text(session::settings_to_text(s));
  EXPECT_EQ(back.gamepad_elevator, s.gamepad_elevator);
  EXPECT_EQ(back.gamepad_throttle, s.gamepad_throttle);
  EXPECT_EQ(back.gamepad_aileron, s.gamepad_aileron);
  const session::Settings bad =
      session::settings_from_text("gamepad_aileron=0.99,0,0\ngamepad_elevator=0.1,2,0\ngamepad_throttle=0.1,0\n");
  EXPECT_EQ(bad.gamepad_aileron, session::Settings{}.gamepad_aileron);
  EXPECT_EQ(bad.gamepad_elevator, session::Settings{}.gamepad_elevator);
  EXPECT_EQ(bad.gamepad_throttle, session::Settings{}.gamepad_throttle);
}

class VirtualStick : public testing::Test {
 protected:
  void SetUp() override { ASSERT_EQ(SDL_Init(SDL_INIT_EVENTS), 0) << SDL_GetError(); }
  void TearDown() override {
    pad_.close();
    if (index_ >= 0) SDL_JoystickDetachVirtual(index_);
    SDL_Quit();
  }
  // Attaches a virtual device and hands the events it brings to the gamepad.
  void attach(SDL_JoystickType type, int axes) {
    pad_.start();
    index_ = SDL_JoystickAttachVirtual(type, axes, 4, 0);
    ASSERT_GE(index_, 0) << SDL_GetError();
    pump();
    ASSERT_TRUE(pad_.connected());
    handle_ = SDL_JoystickFromInstanceID(SDL_JoystickGetDeviceInstanceID(index_));
    ASSERT_NE(handle_, nullptr);
  }
  void pump() {
    SDL_Event e;
    while (SDL_PollEvent(&e)) pad_.device_event(e);
  }
  void set_axis(int axis, Sint16 value) {
    ASSERT_EQ(SDL_JoystickSetVirtualAxis(handle_, axis, value), 0) << SDL_GetError();
    SDL_JoystickUpdate();
    pump();
  }

  test::ScopedEnv driver_{"SDL_VIDEODRIVER", "dummy"};
  FlyGamepad pad_;
  int index_ = -1;
  SDL_Joystick* handle_ = nullptr;
};

TEST_F(VirtualStick, AGameControllersLeftStickFliesAndItsRightTriggerIsTheThrottle) {
  attach(SDL_JOYSTICK_TYPE_GAMECONTROLLER, SDL_CONTROLLER_AXIS_MAX);
  set_axis(SDL_CONTROLLER_AXIS_LEFTX, 32767);
  set_axis(SDL_CONTROLLER_AXIS_LEFTY, -32767);  // pushed forward
  set_axis(SDL_CONTROLLER_AXIS_TRIGGERRIGHT, 32767);
  const std::optional<FlyControls> c = pad_.read(GamepadPrefs{});
  ASSERT_TRUE(c);
  EXPECT_DOUBLE_EQ(c->aileron, 1.0);
  EXPECT_DOUBLE_EQ(c->elevator, 1.0);  // forward: nose down, FlightGear's +1
  EXPECT_DOUBLE_EQ(c->throttle, 1.0);
  SDL_JoystickDetachVirtual(index_);
  index_ = -1;
  pump();
  EXPECT_FALSE(pad_.connected());  // pulled out
  EXPECT_FALSE(pad_.read(GamepadPrefs{}));
}

TEST_F(VirtualStick, AStickWithoutAMappingIsReadRaw) {
  attach(SDL_JOYSTICK_TYPE_FLIGHT_STICK, 4);
  set_axis(0, -32767);
  set_axis(1, 16384);   // pulled back half way
  set_axis(3, -32767);  // the lever forward: full throttle
  const std::optional<FlyControls> c = pad_.read(GamepadPrefs{});
  ASSERT_TRUE(c);
  EXPECT_DOUBLE_EQ(c->aileron, -1.0);
  EXPECT_NEAR(c->elevator, -(16384.0 / 32767.0 - 0.1) / 0.9, 1e-9);
  EXPECT_DOUBLE_EQ(c->throttle, 1.0);
}

}  // namespace
}  // namespace gyropanel::window
