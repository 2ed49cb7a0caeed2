#include "gyropanel/window/keys.hpp"

#include <SDL.h>

namespace gyropanel::window {

KeyAction key_action(std::int32_t key, std::uint16_t mod) {
  const bool shift = mod & KMOD_SHIFT;
  const bool ctrl = mod & KMOD_CTRL;
  const bool alt = mod & KMOD_ALT;
  if (ctrl) {
    if (key == SDLK_q) return {Action::Quit};
    if (key == SDLK_o) return {Action::Open};
    if (key == SDLK_z) return {shift ? Action::Redo : Action::Undo};
    if (key == SDLK_y) return {Action::Redo};
    if (key == SDLK_s) return {shift ? Action::SaveAs : Action::Save};
    if (key == SDLK_n) return {Action::NewFlight};
    if (key == SDLK_e) return {Action::TogglePane};
    return {};
  }
  if (alt) return {};
  switch (key) {
    case SDLK_SPACE: return {Action::TogglePlay};
    case SDLK_LEFT: return {shift ? Action::Back10s : Action::StepBack};
    case SDLK_RIGHT: return {shift ? Action::Forward10s : Action::StepForward};
    case SDLK_HOME: return {Action::Home};
    case SDLK_END: return {Action::End};
    case SDLK_PLUS:
    case SDLK_KP_PLUS:
    case SDLK_EQUALS: return {Action::Faster};  // '+' is Shift+'=' on most layouts
    case SDLK_MINUS:
    case SDLK_KP_MINUS: return {Action::Slower};
    case SDLK_f: return {Action::Fullscreen};
    case SDLK_ESCAPE: return {Action::Quit};
    case SDLK_F1:
    case SDLK_QUESTION: return {Action::Help};
    case SDLK_SLASH: return shift ? KeyAction{Action::Help} : KeyAction{};
    case SDLK_l: return {Action::ToggleLoop};
    case SDLK_u: return {Action::ToggleUnits};
    case SDLK_e: return {Action::TogglePane};
    case SDLK_RIGHTBRACKET: return {Action::KollsmanUp};
    case SDLK_LEFTBRACKET: return {Action::KollsmanDown};
    case SDLK_c: return {Action::ToggleCage};
    case SDLK_h: return {Action::HeadingToCompass};
    case SDLK_i: return {Action::ToggleInstruments};
    default: break;
  }
  if (key >= SDLK_1 && key <= SDLK_9) return {Action::JumpManeuver, int(key - SDLK_1) + 1};
  if (key >= SDLK_KP_1 && key <= SDLK_KP_9) return {Action::JumpManeuver, int(key - SDLK_KP_1) + 1};
  return {};
}

bool acts_while_typing(std::int32_t key, std::uint16_t mod) {
  if (!(mod & KMOD_CTRL) || (mod & KMOD_ALT)) return false;
  const Action a = key_action(key, mod).action;
  return a == Action::Save || a == Action::SaveAs || a == Action::Quit;
}

const std::vector<ShortcutHelp>& shortcut_help() {
  static const std::vector<ShortcutHelp> kHelp{
      {"Space", "play / pause"},
      {"Left / Right", "one sample back / forward"},
      {"Shift+Left / Right", "10 s back / forward"},
      {"Home / End", "start / end of the flight"},
      {"+ / -", "faster / slower (0.1x ... 64x, then max)"},
      {"1 ... 9", "jump to that maneuver"},
      {"L", "loop on / off"},
      {"U", "units: aviation / SI"},
      {"F", "fullscreen"},
      {"[ / ] or wheel on the altimeter", "altimeter setting 1 hPa down / up"},
      {"C", "cage / uncage the attitude indicator"},
      {"H (wheel on the dial: 1 deg)", "set the heading indicator to the compass"},
      {"I", "instruments: real / ideal"},
      {"P / Shift+P", "fly it yourself from here / from the start (F1 then lists the flight keys)"},
      {"Ctrl+O", "open a flight table"},
      {"E or Ctrl+E", "the table editor and analysis pane"},
      {"Ctrl+Z", "undo an edit of the table"},
      {"Ctrl+Shift+Z or Ctrl+Y", "redo"},
      {"Ctrl+S / Ctrl+Shift+S", "save / save as"},
      {"Ctrl+N", "new flight from a template"},
      {"F1 or ?", "this help"},
      {"Esc or Ctrl+Q", "quit (Esc closes this help first)"},
  };
  return kHelp;
}

}  // namespace gyropanel::window
