#pragma once
// The cockpit window's state, shared by the event loop (cockpit.cpp) and the widgets
// (cockpit_ui.cpp).
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "flight_session.hpp"
#include "gyropanel/kinematics.hpp"
#include "keys.hpp"
#include "panel_painter.hpp"
#include "path_completion.hpp"
#include "replay_clock.hpp"
#include "settings.hpp"

struct SDL_Window;
struct SDL_Renderer;

namespace gyropanel::app {

struct Cockpit {
  SDL_Window* window = nullptr;
  SDL_Renderer* renderer = nullptr;
  std::unique_ptr<PanelPainter> painter;

  Settings settings;
  std::string settings_file;
  std::string aircraft_path;  // --aircraft, empty for the built-in profile
  SimOptions sim;

  std::optional<FlightSession> session;
  ReplayClock clock;
  gauges::UnitSystem units = gauges::UnitSystem::Aviation;

  float ui_scale = 1.0f;
  bool quit = false;
  bool fullscreen = false;
  bool show_help = false;
  bool open_dialog_requested = false;
  std::string open_path;  // the Open box's text
  Completion completion;
  bool error_requested = false;
  std::string error_title;
  std::vector<std::string> error_lines;

  // Loads a flight table (or a built-in one) and starts its replay at 0. On failure keeps
  // the current flight and shows the diagnostics.
  bool open_flight(const std::string& path, bool remember = true);
  void apply(KeyAction a);
  void toggle_fullscreen();
  void set_units(gauges::UnitSystem u);

  float ui_px() const { return std::round(15.0f * ui_scale); }
  // Heights of the menu bar and of the replay bar (0 when hidden), known before the frame.
  float menu_height() const;
  float controls_height() const;

  // The widgets: menu bar, replay bar, help overlay, Open and error dialogs.
  void draw_ui();
};

}  // namespace gyropanel::app
