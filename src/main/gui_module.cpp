// The part of gyropanel that draws — the cockpit window and `render` — as a module that the
// program loads (dlopen) only when a command needs it, so that the headless commands start
// without SDL and the libraries behind it (X11, Wayland, PulseAudio, D-Bus).
#include <string>

#include "gyropanel/main/gui_module_abi.hpp"
#include "gyropanel/render/render_command.hpp"
#include "gyropanel/window/app_entry.hpp"

#define GYROPANEL_EXPORT extern "C" __attribute__((visibility("default")))

GYROPANEL_EXPORT const char* gyropanel_gui_abi() {
  static const std::string abi = gyropanel::main::gui_module_abi();
  return abi.c_str();
}

GYROPANEL_EXPORT int gyropanel_gui_run_cockpit(const gyropanel::cli::CockpitRequest* request) {
  return gyropanel::window::run_cockpit(*request);
}

GYROPANEL_EXPORT int gyropanel_gui_run_render(const gyropanel::cli::RenderRequest* request) {
  return gyropanel::render::run_render(*request);
}
