#pragma once
// The window's fly mode (docs/flying.md): P flies from the replay's time, Shift+P from the
// table's start; FlightGear's keys fly (session/fly_session.hpp); the panel shows the real
// instruments on the flight; P or Esc stops, and the flown path, fitted as the import fits a
// track, opens as a new unsaved flight.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gyropanel/gauges/panel.hpp"
#include "gyropanel/session/fly_session.hpp"
#include "gyropanel/window/fly_gamepad.hpp"
#include "gyropanel/window/fly_prefs.hpp"
#include "gyropanel/window/keys.hpp"

namespace gyropanel::window {

struct Cockpit;

struct FlyMode {
  std::optional<session::FlySession> session;  // while flying
  bool show_keys = false;                      // F1 while flying: the flight keys
  FlyGamepad gamepad;                          // shaped by the preferences of the moment (app.prefs.settings)
  GamepadPrefsBox prefs;                       // View > Gamepad... (fly_prefs.hpp)
  std::optional<FlyControls> last_axes;        // the device's last reading: only a change flies
  bool active() const { return session.has_value(); }
};

// A device plugged in or out (SDL_CONTROLLERDEVICE*, SDL_JOYDEVICE*): true when it was one.
bool fly_device_event(Cockpit& app, const SDL_Event& e);

// The flight key of an SDL key, nothing for any other (the keypad's 4 6 8 2 9 3 5, the arrows,
// PgUp and PgDn).
std::optional<session::FlyKey> flight_key(std::int32_t key);

// A key pressed (or repeated by the key's auto-repeat) outside any text box: true when fly mode
// took it (P, Shift+P; while flying the flight keys, F1 and Esc).
bool fly_key(Cockpit& app, std::int32_t key, std::uint16_t mod);

// Not while the table has unsaved edits (the status line says so): its end opens a new table.
void start_flying(Cockpit& app, bool from_start);
// Ends the flight and opens what was flown as a new unsaved table; false (and why in the status
// line) when too little was flown or the table did not read back.
bool stop_flying(Cockpit& app);

// Every frame: the flight advanced by the frame's time.
void fly_frame(Cockpit& app, double frame_s);
// The panel while flying: the real instruments on the flight, the clock at the flight time.
gauges::PanelData fly_panel_data(const Cockpit& app);
// The control positions, the STALL warning and (F1) the flight keys (fly_ui.cpp), and the
// gamepad preferences while they are open.
void draw_fly_ui(Cockpit& app);

const std::vector<ShortcutHelp>& flight_key_help();

}  // namespace gyropanel::window
