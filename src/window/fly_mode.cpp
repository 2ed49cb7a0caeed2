// The window's fly mode: its keys, its start from the replay, its frames and its end as a new
// unsaved table (fly_mode.hpp).
#include "gyropanel/window/fly_mode.hpp"

#include <SDL.h>

#include <cstdio>

#include "gyropanel/interop/flown_table.hpp"
#include "gyropanel/window/cockpit.hpp"

namespace gyropanel::window {

using session::FlyKey;

std::optional<FlyKey> flight_key(std::int32_t key) {
  switch (key) {
    case SDLK_LEFT:
    case SDLK_KP_4: return FlyKey::AileronLeft;
    case SDLK_RIGHT:
    case SDLK_KP_6: return FlyKey::AileronRight;
    case SDLK_UP:
    case SDLK_KP_8: return FlyKey::ElevatorDown;  // FlightGear: up is the stick forward
    case SDLK_DOWN:
    case SDLK_KP_2: return FlyKey::ElevatorUp;
    case SDLK_PAGEUP:
    case SDLK_KP_9: return FlyKey::ThrottleUp;
    case SDLK_PAGEDOWN:
    case SDLK_KP_3: return FlyKey::ThrottleDown;
    case SDLK_KP_5: return FlyKey::Centre;
    default: return std::nullopt;
  }
}

bool fly_key(Cockpit& app, std::int32_t key, std::uint16_t mod) {
  if (mod & (KMOD_CTRL | KMOD_ALT)) return false;
  if (key == SDLK_p) {
    if (app.fly.active())
      stop_flying(app);
    else
      start_flying(app, (mod & KMOD_SHIFT) != 0);
    return true;
  }
  if (!app.fly.active()) return false;
  if (const std::optional<FlyKey> k = flight_key(key)) {
    app.fly.session->press(*k);
    return true;
  }
  if (key == SDLK_F1) {
    app.fly.show_keys = !app.fly.show_keys;
    return true;
  }
  if (key == SDLK_ESCAPE) {
    if (app.fly.show_keys)
      app.fly.show_keys = false;
    else
      stop_flying(app);
    return true;
  }
  return false;
}

void start_flying(Cockpit& app, bool from_start) {
  if (!app.replay.session || app.fly.active()) return;
  // Flying would show the live instruments uncovered and fly on past the questions: no peeking.
  if (app.lesson_pane.run) {
    app.editor_pane.set_status("Flying is for outside a lesson: leave the lesson (Lessons menu) to fly");
    return;
  }
  // The flight opens as a new table when it ends: the table's unsaved edits would be dropped.
  if (app.editor_pane.editor->dirty()) {
    app.editor_pane.set_status(
        "Save the table's edits (Ctrl+S) or undo them before flying: the flight opens as a new table");
    return;
  }
  const FlightSession& s = *app.replay.session;
  const FlightSettings settings = app.replay.instruments.settings.applied_to(s.plan().settings);
  app.replay.clock.pause();
  app.fly.gamepad.start();
  app.fly.last_axes.reset();
  app.fly.session.emplace(session::fly_from_replay(*s.trajectory, settings, from_start ? 0.0 : app.replay.clock.time(),
                                                   s.instruments.get()));
  app.editor_pane.set_status(
      "Flying: arrows or keypad fly, PgUp/PgDn throttle, keypad 5 centres, F1 the keys, P stops");
}

bool stop_flying(Cockpit& app) {
  if (!app.fly.active()) return false;
  session::FlySession flight = std::move(*app.fly.session);
  app.fly.session.reset();
  app.fly.show_keys = false;
  flight.stop();
  if (flight.flown().samples.size() < 2) {
    app.editor_pane.set_status("Nothing was flown");
    return false;
  }
  const std::string name = "flown.csv";
  const interop::FlownTable t =
      interop::record_flown_table(flight.flown(), flight.settings(), flight.start_offset_s(), interop::kFlownTolerance,
                                  name, "Flown in the gyropanel window.");
  if (!t.ok) {
    app.dialogs.show_error("The flight could not be recorded", {"the fitted table does not read back"});
    return false;
  }
  app.editor_pane.editor->set_pilot_actions({});
  app.editor_pane.editor->new_from_text(t.table_text, name);
  app.editor_pane.table_ui.reset();
  char status[160];
  std::snprintf(status, sizeof status, "Flown: %d maneuvers, within %.1f m and %.1f m of the flight (Save As keeps it)",
                t.plan.maneuver_count(), t.deviation.max_horizontal_m, t.deviation.max_vertical_m);
  app.editor_pane.set_status(status);
  return true;
}

bool fly_device_event(Cockpit& app, const SDL_Event& e) {
  const bool device = app.fly.gamepad.device_event(e);
  if (device) app.fly.last_axes.reset();
  return device;
}

void fly_frame(Cockpit& app, double frame_s) {
  if (!app.fly.active()) return;
  // The stick flies when it moves; at rest it leaves the keys' controls as they are.
  app.fly.gamepad.update();
  if (const std::optional<FlyControls> axes = app.fly.gamepad.read(gamepad_prefs_of(app.prefs.settings))) {
    const std::optional<FlyControls> last = app.fly.last_axes;
    app.fly.last_axes = axes;
    if (last) {
      FlyControls c = app.fly.session->controls();
      if (axes->aileron != last->aileron) c.aileron = axes->aileron;
      if (axes->elevator != last->elevator) c.elevator = axes->elevator;
      if (axes->throttle != last->throttle) c.throttle = axes->throttle;
      app.fly.session->set_controls(c);
    }
  }
  app.fly.session->advance(frame_s);
}

gauges::PanelData fly_panel_data(const Cockpit& app) {
  const session::FlySession& f = *app.fly.session;
  gauges::PanelData d;
  d.readings = f.readings();
  d.mode = InstrumentMode::Real;
  d.clock.t_s = f.start_offset_s() + f.flight_time_s();
  d.clock.duration_s = d.clock.t_s;
  d.clock.note = f.state().stalled ? "STALL" : "flying";
  const AircraftProfile& profile = f.profile();
  for (std::size_t i = 0; i < profile.tanks.size() && i < d.tank_names.size(); ++i) {
    d.tank_names[i] = profile.tanks[i].name;
    d.tank_capacity_kg[i] = profile.tanks[i].capacity_kg;
  }
  return d;
}

const std::vector<ShortcutHelp>& flight_key_help() {
  static const std::vector<ShortcutHelp> kHelp{
      {"Left / Right, keypad 4 / 6", "aileron: roll left / right (held, it keeps rolling)"},
      {"Up / Down, keypad 8 / 2", "elevator: nose down / nose up (FlightGear's)"},
      {"PgUp / PgDn, keypad 9 / 3", "throttle up / down"},
      {"keypad 5", "centre the aileron and the elevator"},
      {"P or Esc", "stop flying: the flight opens as a new table"},
      {"F1", "these keys"},
  };
  return kHelp;
}

}  // namespace gyropanel::window
