#pragma once
// What the cockpit remembers between runs, in $XDG_CONFIG_HOME/gyropanel/settings.ini
// (~/.config when XDG_CONFIG_HOME is unset or not absolute), never the working directory.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gyropanel::session {

// A gamepad axis in fly mode (window/fly_gamepad.hpp), kept as "DEAD_ZONE,INVERT,EXPO"
// ("0.1,0,0"): the dead zone 0 .. 0.95, inversion 0 or 1, expo 0 .. 1.
struct GamepadAxis {
  double dead_zone = 0.1;  // FlightGear's dead band on aileron and elevator
  bool invert = false;
  double expo = 0.0;  // 0: linear; 1: cubic (finer near the centre)
  bool operator==(const GamepadAxis&) const = default;
};

struct Settings {
  int window_width = 1280;
  int window_height = 800;
  bool maximized = false;
  std::string units = "aviation";  // "aviation" | "si"
  bool show_controls = true;       // the replay bar under the panel (layout)
  bool show_side_pane = false;     // the editor and analysis pane right of the panel
  int side_pane_width = 560;       // its width in pixels (the splitter)
  std::string side_pane_tab = "Table";
  bool loop = false;
  double speed = 1.0;
  std::vector<std::string> recent_files;  // most recent first, absolute paths
  GamepadAxis gamepad_aileron, gamepad_elevator;
  GamepadAxis gamepad_throttle{0.0, false, 0.0};
};
inline constexpr std::size_t kMaxRecentFiles = 10;

// The directory (not created), or empty when neither XDG_CONFIG_HOME nor HOME is usable.
std::string config_dir();
std::string settings_path();  // config_dir() + "/settings.ini", or empty

std::string settings_to_text(const Settings& s);
Settings settings_from_text(std::string_view text);  // unknown keys and bad values are skipped

Settings load_settings(const std::string& path);  // defaults when missing or unreadable
// Writes atomically: a temporary file in the same directory, fsync, rename, fsync of the
// directory. Creates the directory. On failure returns false and sets *error.
bool save_settings(const std::string& path, const Settings& s, std::string* error = nullptr);

// Puts path (made absolute) first in the recent list, without duplicates, at most kMaxRecentFiles.
void add_recent_file(Settings& s, const std::string& path);
// Takes path (as add_recent_file makes it absolute) off the recent list, if it is there.
void remove_recent_file(Settings& s, const std::string& path);

}  // namespace gyropanel::session
