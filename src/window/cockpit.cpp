// What the cockpit's keys do, and the small operations of its parts. The window's life
// (events, frames) is in cockpit_window.cpp.
#include "gyropanel/window/cockpit.hpp"

#include <cstdio>
#include <string>

#include <SDL.h>

namespace gyropanel::window {

void Cockpit::set_units(gauges::UnitSystem u) {
  if (u == prefs.units) return;
  prefs.units = u;
  prefs.settings.units = gauges::unit_system_name(u);
  if (display.painter) display.painter->cache().clear();  // the faces carry the prefs.units
}

void Display::toggle_fullscreen() {
  fullscreen = !fullscreen;
  SDL_SetWindowFullscreen(window, fullscreen ? SDL_WINDOW_FULLSCREEN_DESKTOP : 0);
}

void Display::set_title(const std::string& title) {
  if (!window || title == shown_title) return;
  SDL_SetWindowTitle(window, title.c_str());
  shown_title = title;
}

void Cockpit::apply(KeyAction a) {
  switch (a.action) {
    case Action::None: break;
    case Action::TogglePlay: replay.clock.toggle(); break;
    case Action::StepBack: replay.clock.step(-1); break;
    case Action::StepForward: replay.clock.step(1); break;
    case Action::Back10s: replay.clock.seek_relative(-10.0); break;
    case Action::Forward10s: replay.clock.seek_relative(10.0); break;
    case Action::Home: replay.clock.seek(0.0); break;
    case Action::End: replay.clock.seek(replay.clock.duration()); break;
    case Action::Faster: replay.clock.faster(); break;
    case Action::Slower: replay.clock.slower(); break;
    case Action::JumpManeuver:
      if (replay.session && a.maneuver >= 1 && a.maneuver <= replay.session->plan().maneuver_count())
        replay.clock.seek(replay.session->maneuver_start_s(a.maneuver));
      break;
    case Action::Fullscreen: display.toggle_fullscreen(); break;
    case Action::Quit:
      if (dialogs.show_help)
        dialogs.show_help = false;
      else
        request_quit();
      break;
    case Action::Help: dialogs.show_help = !dialogs.show_help; break;
    case Action::ToggleLoop: replay.clock.set_loop(!replay.clock.loop()); break;
    case Action::ToggleUnits:
      set_units(prefs.units == gauges::UnitSystem::Aviation ? gauges::UnitSystem::Si : gauges::UnitSystem::Aviation);
      break;
    case Action::Open: dialogs.open.requested = true; break;
    case Action::Undo: undo(); break;
    case Action::Redo: redo(); break;
    case Action::Save: save(); break;
    case Action::SaveAs:
      dialogs.save_as.then = {};
      dialogs.save_as.requested = true;
      break;
    case Action::NewFlight: guarded({Step::New}); break;
    case Action::TogglePane: prefs.settings.show_side_pane = !prefs.settings.show_side_pane; break;
    case Action::KollsmanUp: turn_kollsman(1); break;
    case Action::KollsmanDown: turn_kollsman(-1); break;
    case Action::ToggleCage: toggle_attitude_cage(); break;
    case Action::HeadingToCompass: set_heading_indicator_to_compass(); break;
    case Action::ToggleInstruments: toggle_instrument_mode(); break;
  }
}

}  // namespace gyropanel::window
