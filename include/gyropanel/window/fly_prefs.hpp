#pragma once
// View > Gamepad...: the preferences of the fly mode's gamepad (fly_gamepad.hpp). Per axis a
// dead zone, an inversion and an expo, each applied at once (the fly mode shapes the device's
// axes with the preferences of the moment) and saved with the other settings, atomically
// (session/settings.hpp); the connected device's raw and shaped axes shown live.
#include <array>
#include <string>

#include "gyropanel/window/fly_gamepad.hpp"

namespace gyropanel::window {

struct Cockpit;

enum class GamepadAxisId { Aileron, Elevator, Throttle };
inline constexpr std::array<GamepadAxisId, 3> kGamepadAxes{GamepadAxisId::Aileron, GamepadAxisId::Elevator,
                                                           GamepadAxisId::Throttle};
const char* gamepad_axis_name(GamepadAxisId id);  // "Aileron", "Elevator", "Throttle"

// One axis as the dialog shows it: the device's value and what the shape makes of it.
struct GamepadAxisView {
  double raw = 0.0;
  double shaped = 0.0;
  bool signed_range = true;  // -1 .. 1 (the throttle: 0 .. 1)
};

// What the dialog shows of the device; connected false: "no gamepad connected".
struct GamepadView {
  bool connected = false;
  std::string device;                     // its name
  bool game_controller = false;           // a GameController mapping (false: a raw joystick)
  std::array<GamepadAxisView, 3> axes{};  // by GamepadAxisId
};
GamepadView gamepad_view(const FlyGamepad& pad, const GamepadPrefs& prefs);

// The dialog's state (FlyMode::prefs).
struct GamepadPrefsBox {
  bool open = false;
  std::string error;  // why the last save failed ("" when it did not)
  GamepadView shown;  // what the dialog drew last
};

AxisShape& gamepad_axis(GamepadPrefs& prefs, GamepadAxisId id);
// The axis's shape in the preferences, in effect from the next frame on; kept within the ranges
// settings.ini takes (dead zone 0 .. 0.95, expo 0 .. 1).
void set_gamepad_axis(Cockpit& app, GamepadAxisId id, const AxisShape& shape);
// Every axis back to the defaults (session::Settings's), then saved.
bool reset_gamepad_prefs(Cockpit& app);
// Writes the settings now (atomically); false with the reason in app.fly.prefs.error.
bool save_gamepad_prefs(Cockpit& app);

// Opens the dialog; the gamepad subsystem starts so that devices plugged in are seen.
void open_gamepad_prefs(Cockpit& app);
// Every frame: the dialog while it is open (fly_prefs_ui.cpp).
void draw_gamepad_prefs(Cockpit& app);

}  // namespace gyropanel::window
