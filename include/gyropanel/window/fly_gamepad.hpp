#pragma once
// Gamepads and joysticks in fly mode: SDL's GameController (left stick aileron and elevator,
// the right trigger throttle) with a raw-joystick fallback for sticks without a mapping (axis 0
// aileron, 1 elevator, 3 throttle, FlightGear's defaults), hot-plugged, each axis shaped by a
// dead zone, an inversion and an expo.
#include <SDL.h>

#include <optional>
#include <string>

#include "gyropanel/model/point_mass.hpp"
#include "gyropanel/session/settings.hpp"

namespace gyropanel::window {

// Kept in the preferences (settings.ini's gamepad_aileron, gamepad_elevator, gamepad_throttle).
using AxisShape = session::GamepadAxis;

// A stick's value in -1 .. 1 shaped: zero within the dead zone, rescaled to reach 1 at the stop,
// out = (1 - expo) x + expo x^3, negated when inverted.
double shape_axis(double value, const AxisShape& shape);

struct GamepadPrefs {
  AxisShape aileron, elevator;
  AxisShape throttle{0.0, false, 0.0};
};
// The shapes the preferences keep (settings.ini), and the defaults put back by Reset.
GamepadPrefs gamepad_prefs_of(const session::Settings& s);
void set_gamepad_prefs(session::Settings& s, const GamepadPrefs& prefs);

class FlyGamepad {
 public:
  FlyGamepad() = default;
  FlyGamepad(const FlyGamepad&) = delete;
  FlyGamepad& operator=(const FlyGamepad&) = delete;
  ~FlyGamepad() { close(); }

  // Starts SDL's game controller and joystick subsystems (once); devices come as events.
  void start();
  // SDL_CONTROLLERDEVICEADDED / REMOVED, SDL_JOYDEVICEADDED / REMOVED: true when it was one.
  bool device_event(const SDL_Event& e);
  bool connected() const { return controller_ || joystick_; }
  // The devices' axes brought up to date (SDL_JoystickUpdate), before a frame reads them.
  void update() const;
  // The controls the device's axes give (throttle 0 .. 1); nothing without a device.
  std::optional<FlyControls> read(const GamepadPrefs& prefs) const;
  // The same axes before shaping (the stick's aileron and elevator in -1 .. 1, elevator + with
  // the stick forward; the throttle 0 .. 1); nothing without a device.
  std::optional<FlyControls> read_raw() const;
  // The device's name ("" without one) and whether SDL has a GameController mapping for it
  // (false: a raw joystick, read by its axis numbers).
  std::string name() const;
  bool is_game_controller() const { return controller_ != nullptr; }
  void close();

 private:
  void open(int device_index);

  bool started_ = false;
  SDL_GameController* controller_ = nullptr;
  SDL_Joystick* joystick_ = nullptr;  // the raw fallback (no mapping)
  SDL_JoystickID id_ = -1;
};

}  // namespace gyropanel::window
