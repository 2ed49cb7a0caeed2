#pragma once
// The cockpit's keyboard: one table from key to action, shared by the event loop, the help
// overlay and the tests.
#include <cstdint>
#include <vector>

namespace gyropanel::window {

enum class Action {
  None,
  TogglePlay,
  StepBack,
  StepForward,
  Back10s,
  Forward10s,
  Home,
  End,
  Faster,
  Slower,
  JumpManeuver,
  Fullscreen,
  Quit,
  Help,
  ToggleLoop,
  ToggleUnits,
  Open,
  // The table editor.
  Undo,
  Redo,
  Save,
  SaveAs,
  NewFlight,
  TogglePane,
  // The knobs and the instrument model.
  KollsmanUp,
  KollsmanDown,
  ToggleCage,
  HeadingToCompass,
  ToggleInstruments,
};

struct KeyAction {
  Action action = Action::None;
  int maneuver = 0;  // for JumpManeuver: 1 ... 9
};

// key is an SDL_Keycode, mod an SDL_Keymod mask.
KeyAction key_action(std::int32_t key, std::uint16_t mod);
// While a text field has the keyboard (a table cell, a path box) only these still act:
// Ctrl+S, Ctrl+Shift+S and Ctrl+Q; every other key goes to the text (Ctrl+Z undoes typing).
bool acts_while_typing(std::int32_t key, std::uint16_t mod);

struct ShortcutHelp {
  const char* keys;
  const char* what;
};
const std::vector<ShortcutHelp>& shortcut_help();
// A window in the middle of the screen listing keys (F1's shortcuts, the fly mode's keys), with
// an optional line under them; `open` is cleared by its close button (cockpit_ui.cpp).
void key_list_window(const char* title, bool* open, const std::vector<ShortcutHelp>& keys,
                     const char* footer = nullptr);

}  // namespace gyropanel::window
