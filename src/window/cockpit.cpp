// gyropanel [FLIGHT.csv]: the cockpit window's start, and what its keys do. The
// window itself (events, frames) is in cockpit_window.cpp.
#include "gyropanel/window/cockpit.hpp"

#include <cstdio>
#include <string>

#include <SDL.h>

#include "gyropanel/window/app_entry.hpp"
#include "gyropanel/window/cockpit_window.hpp"
#include "gyropanel/cli/exit_codes.hpp"

namespace gyropanel::app {

void Cockpit::set_units(gauges::UnitSystem u) {
  if (u == units) return;
  units = u;
  settings.units = gauges::unit_system_name(u);
  if (painter) painter->cache().clear();  // the faces carry the units
}

void Cockpit::toggle_fullscreen() {
  fullscreen = !fullscreen;
  SDL_SetWindowFullscreen(window, fullscreen ? SDL_WINDOW_FULLSCREEN_DESKTOP : 0);
}

void Cockpit::apply(KeyAction a) {
  switch (a.action) {
    case Action::None: break;
    case Action::TogglePlay: clock.toggle(); break;
    case Action::StepBack: clock.step(-1); break;
    case Action::StepForward: clock.step(1); break;
    case Action::Back10s: clock.seek_relative(-10.0); break;
    case Action::Forward10s: clock.seek_relative(10.0); break;
    case Action::Home: clock.seek(0.0); break;
    case Action::End: clock.seek(clock.duration()); break;
    case Action::Faster: clock.faster(); break;
    case Action::Slower: clock.slower(); break;
    case Action::JumpManeuver:
      if (session && a.maneuver >= 1 && a.maneuver <= session->plan().maneuver_count())
        clock.seek(session->maneuver_start_s(a.maneuver));
      break;
    case Action::Fullscreen: toggle_fullscreen(); break;
    case Action::Quit:
      if (show_help) show_help = false;
      else request_quit();
      break;
    case Action::Help: show_help = !show_help; break;
    case Action::ToggleLoop: clock.set_loop(!clock.loop()); break;
    case Action::ToggleUnits:
      set_units(units == gauges::UnitSystem::Aviation ? gauges::UnitSystem::Si : gauges::UnitSystem::Aviation);
      break;
    case Action::Open: open_dialog_requested = true; break;
    case Action::Undo: undo(); break;
    case Action::Redo: redo(); break;
    case Action::Save: save(); break;
    case Action::SaveAs:
      after_save_as = {};
      save_as_requested = true;
      break;
    case Action::NewFlight: guarded({Step::New}); break;
    case Action::TogglePane: settings.show_side_pane = !settings.show_side_pane; break;
  }
}

namespace {

int cockpit_main(Cockpit& app, const std::string& flight) {
  if (const int status = load_first_flight(app, flight); status != cli::kExitOk) return status;
  FrameLoop loop;
  if (const int status = open_window(app, loop); status != cli::kExitOk) return status;
  while (!app.quit) run_frame(app, loop);
  close_window(app, loop);
  return cli::kExitOk;
}

}  // namespace

int run_cockpit(const cli::CockpitRequest& request) {
  Cockpit app;
  app.settings_file = settings_path();
  app.settings = load_settings(app.settings_file);
  app.aircraft_path = request.aircraft_path;
  app.sim = request.sim;
  app.units = (request.units.empty() ? app.settings.units : request.units) == "si" ? gauges::UnitSystem::Si
                                                                   : gauges::UnitSystem::Aviation;
  app.settings.units = gauges::unit_system_name(app.units);
  app.clock.set_loop(app.settings.loop);
  app.clock.set_speed(app.settings.speed);
  return cockpit_main(app, request.flight);
}

}  // namespace gyropanel::app
