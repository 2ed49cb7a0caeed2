// The gamepad preferences' state: the device's view, an axis changed, reset and saved
// (fly_prefs.hpp; the widgets are in fly_prefs_ui.cpp).
#include "gyropanel/window/fly_prefs.hpp"

#include <algorithm>

#include "gyropanel/window/cockpit.hpp"

namespace gyropanel::window {

const char* gamepad_axis_name(GamepadAxisId id) {
  switch (id) {
    case GamepadAxisId::Aileron: return "Aileron";
    case GamepadAxisId::Elevator: return "Elevator";
    case GamepadAxisId::Throttle: return "Throttle";
  }
  return "";
}

AxisShape& gamepad_axis(GamepadPrefs& prefs, GamepadAxisId id) {
  switch (id) {
    case GamepadAxisId::Aileron: return prefs.aileron;
    case GamepadAxisId::Elevator: return prefs.elevator;
    case GamepadAxisId::Throttle: break;
  }
  return prefs.throttle;
}

GamepadView gamepad_view(const FlyGamepad& pad, const GamepadPrefs& prefs) {
  GamepadView v;
  const std::optional<FlyControls> raw = pad.read_raw(), shaped = pad.read(prefs);
  if (!raw || !shaped) return v;
  v.connected = true;
  v.device = pad.name();
  v.game_controller = pad.is_game_controller();
  v.axes = {GamepadAxisView{raw->aileron, shaped->aileron, true},
            GamepadAxisView{raw->elevator, shaped->elevator, true},
            GamepadAxisView{raw->throttle, shaped->throttle, false}};
  return v;
}

void set_gamepad_axis(Cockpit& app, GamepadAxisId id, const AxisShape& shape) {
  GamepadPrefs prefs = gamepad_prefs_of(app.prefs.settings);
  AxisShape& axis = gamepad_axis(prefs, id);
  axis.dead_zone = std::clamp(shape.dead_zone, 0.0, 0.95);
  axis.invert = shape.invert;
  axis.expo = std::clamp(shape.expo, 0.0, 1.0);
  set_gamepad_prefs(app.prefs.settings, prefs);
}

bool reset_gamepad_prefs(Cockpit& app) {
  set_gamepad_prefs(app.prefs.settings, gamepad_prefs_of(session::Settings{}));
  return save_gamepad_prefs(app);
}

bool save_gamepad_prefs(Cockpit& app) {
  std::string error;
  if (save_settings(app.prefs.settings_file, app.prefs.settings, &error)) {
    app.fly.prefs.error.clear();
    return true;
  }
  app.fly.prefs.error = "Not saved: " + error;
  return false;
}

void open_gamepad_prefs(Cockpit& app) {
  app.fly.gamepad.start();
  app.fly.prefs.open = true;
}

}  // namespace gyropanel::window
