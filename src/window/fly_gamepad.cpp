// Gamepads and joysticks in fly mode (fly_gamepad.hpp).
#include "gyropanel/window/fly_gamepad.hpp"

#include <algorithm>
#include <cmath>

namespace gyropanel::window {
namespace {

double stick(Sint16 raw) { return std::clamp(double(raw) / 32767.0, -1.0, 1.0); }

}  // namespace

double shape_axis(double value, const AxisShape& shape) {
  const double v = std::clamp(value, -1.0, 1.0);
  const double dz = std::clamp(shape.dead_zone, 0.0, 0.95);
  const double magnitude = std::abs(v) <= dz ? 0.0 : (std::abs(v) - dz) / (1.0 - dz);
  const double e = std::clamp(shape.expo, 0.0, 1.0);
  const double out = std::copysign((1.0 - e) * magnitude + e * magnitude * magnitude * magnitude, v);
  return shape.invert ? -out : out;
}

void FlyGamepad::start() {
  if (started_) return;
  started_ = SDL_InitSubSystem(SDL_INIT_GAMECONTROLLER | SDL_INIT_JOYSTICK) == 0;
  if (!started_) return;
  for (int i = 0; i < SDL_NumJoysticks() && !connected(); ++i) open(i);
}

void FlyGamepad::open(int device_index) {
  if (connected()) return;
  if (SDL_IsGameController(device_index)) {
    controller_ = SDL_GameControllerOpen(device_index);
    if (controller_) id_ = SDL_JoystickInstanceID(SDL_GameControllerGetJoystick(controller_));
    return;
  }
  joystick_ = SDL_JoystickOpen(device_index);
  if (joystick_) id_ = SDL_JoystickInstanceID(joystick_);
}

void FlyGamepad::update() const {
  if (started_ && connected()) SDL_JoystickUpdate();
}

void FlyGamepad::close() {
  if (controller_) SDL_GameControllerClose(controller_);
  if (joystick_) SDL_JoystickClose(joystick_);
  controller_ = nullptr;
  joystick_ = nullptr;
  id_ = -1;
}

bool FlyGamepad::device_event(const SDL_Event& e) {
  switch (e.type) {
    case SDL_CONTROLLERDEVICEADDED:
    case SDL_JOYDEVICEADDED:
      if (started_) open(e.cdevice.which);  // a device index for both
      return true;
    case SDL_CONTROLLERDEVICEREMOVED:
    case SDL_JOYDEVICEREMOVED:
      if (e.cdevice.which == id_) close();  // an instance id for both
      return true;
    default: return false;
  }
}

GamepadPrefs gamepad_prefs_of(const session::Settings& s) {
  return {s.gamepad_aileron, s.gamepad_elevator, s.gamepad_throttle};
}

void set_gamepad_prefs(session::Settings& s, const GamepadPrefs& prefs) {
  s.gamepad_aileron = prefs.aileron;
  s.gamepad_elevator = prefs.elevator;
  s.gamepad_throttle = prefs.throttle;
}

std::string FlyGamepad::name() const {
  const char* n = controller_ ? SDL_GameControllerName(controller_) : joystick_ ? SDL_JoystickName(joystick_) : nullptr;
  return n ? n : "";
}

std::optional<FlyControls> FlyGamepad::read_raw() const {
  double x = 0.0, y = 0.0, throttle = 0.0;
  if (controller_) {
    x = stick(SDL_GameControllerGetAxis(controller_, SDL_CONTROLLER_AXIS_LEFTX));
    y = stick(SDL_GameControllerGetAxis(controller_, SDL_CONTROLLER_AXIS_LEFTY));
    throttle = stick(SDL_GameControllerGetAxis(controller_, SDL_CONTROLLER_AXIS_TRIGGERRIGHT));
  } else if (joystick_) {
    const int axes = SDL_JoystickNumAxes(joystick_);
    x = axes > 0 ? stick(SDL_JoystickGetAxis(joystick_, 0)) : 0.0;
    y = axes > 1 ? stick(SDL_JoystickGetAxis(joystick_, 1)) : 0.0;
    // A stick's throttle lever: forward (-1) is full.
    throttle = axes > 3 ? (1.0 - stick(SDL_JoystickGetAxis(joystick_, 3))) / 2.0 : 0.0;
  } else {
    return std::nullopt;
  }
  // SDL's y is + when the stick is pulled back; FlightGear's elevator is + forward.
  return FlyControls{x, -y, throttle};
}

std::optional<FlyControls> FlyGamepad::read(const GamepadPrefs& prefs) const {
  const std::optional<FlyControls> raw = read_raw();
  if (!raw) return std::nullopt;
  return FlyControls{shape_axis(raw->aileron, prefs.aileron), shape_axis(raw->elevator, prefs.elevator),
                     std::clamp(shape_axis(raw->throttle, prefs.throttle), 0.0, 1.0)};
}

}  // namespace gyropanel::window
