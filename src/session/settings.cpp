#include "gyropanel/session/settings.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace gyropanel::session {

namespace fs = std::filesystem;

std::string config_dir() {
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  if (xdg && *xdg && xdg[0] == '/') return std::string(xdg) + "/gyropanel";
  const char* home = std::getenv("HOME");
  if (home && *home) return std::string(home) + "/.config/gyropanel";
  return {};
}

std::string settings_path() {
  const std::string dir = config_dir();
  return dir.empty() ? std::string() : dir + "/settings.ini";
}

std::string settings_to_text(const Settings& s) {
  std::ostringstream out;
  out << "# gyropanel cockpit settings, rewritten on exit\n";
  out << "window_width=" << s.window_width << "\n";
  out << "window_height=" << s.window_height << "\n";
  out << "maximized=" << (s.maximized ? 1 : 0) << "\n";
  out << "units=" << s.units << "\n";
  out << "show_controls=" << (s.show_controls ? 1 : 0) << "\n";
  out << "side_pane=" << (s.show_side_pane ? 1 : 0) << "\n";
  out << "side_pane_width=" << s.side_pane_width << "\n";
  out << "side_pane_tab=" << s.side_pane_tab << "\n";
  out << "loop=" << (s.loop ? 1 : 0) << "\n";
  out << "speed=" << s.speed << "\n";
  for (const auto& f : s.recent_files) out << "recent=" << f << "\n";
  const auto axis = [&](const char* key, const GamepadAxis& a) {
    out << key << "=" << a.dead_zone << "," << (a.invert ? 1 : 0) << "," << a.expo << "\n";
  };
  axis("gamepad_aileron", s.gamepad_aileron);
  axis("gamepad_elevator", s.gamepad_elevator);
  axis("gamepad_throttle", s.gamepad_throttle);
  return out.str();
}

namespace {
template <class T>
bool parse_value(std::string_view v, T& out) {
  T tmp{};
  const auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), tmp);
  if (ec != std::errc() || p != v.data() + v.size()) return false;
  out = tmp;
  return true;
}

// "DEAD_ZONE,INVERT,EXPO", each within its range; false (out unchanged) otherwise.
bool parse_gamepad_axis(std::string_view v, GamepadAxis& out) {
  const std::size_t a = v.find(','), b = a == std::string_view::npos ? a : v.find(',', a + 1);
  if (b == std::string_view::npos) return false;
  GamepadAxis g;
  const std::string_view invert = v.substr(a + 1, b - a - 1);
  if (!parse_value(v.substr(0, a), g.dead_zone) || !parse_value(v.substr(b + 1), g.expo)) return false;
  if (!(g.dead_zone >= 0.0 && g.dead_zone <= 0.95 && g.expo >= 0.0 && g.expo <= 1.0)) return false;
  if (invert != "0" && invert != "1") return false;
  g.invert = invert == "1";
  out = g;
  return true;
}
}  // namespace

Settings settings_from_text(std::string_view text) {
  Settings s;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty() || line[0] == '#') continue;
    const auto eq = line.find('=');
    if (eq == std::string_view::npos) continue;
    const std::string_view key = line.substr(0, eq), value = line.substr(eq + 1);
    int i = 0;
    double d = 0;
    if (key == "window_width" && parse_value(value, i) && i >= 200 && i <= 16384)
      s.window_width = i;
    else if (key == "window_height" && parse_value(value, i) && i >= 150 && i <= 16384)
      s.window_height = i;
    else if (key == "maximized")
      s.maximized = value == "1";
    else if (key == "units" && (value == "aviation" || value == "si"))
      s.units = std::string(value);
    else if (key == "show_controls")
      s.show_controls = value != "0";
    else if (key == "side_pane")
      s.show_side_pane = value == "1";
    else if (key == "side_pane_width" && parse_value(value, i) && i >= 200 && i <= 16384)
      s.side_pane_width = i;
    else if (key == "side_pane_tab" && !value.empty() && value.size() < 32)
      s.side_pane_tab = std::string(value);
    else if (key == "loop")
      s.loop = value == "1";
    else if (key == "speed" && parse_value(value, d) && d >= 0.1 && d <= 64)
      s.speed = d;
    else if (key == "recent" && !value.empty() && s.recent_files.size() < kMaxRecentFiles)
      s.recent_files.emplace_back(value);
    else if (key == "gamepad_aileron")
      parse_gamepad_axis(value, s.gamepad_aileron);
    else if (key == "gamepad_elevator")
      parse_gamepad_axis(value, s.gamepad_elevator);
    else if (key == "gamepad_throttle")
      parse_gamepad_axis(value, s.gamepad_throttle);
  }
  return s;
}

Settings load_settings(const std::string& path) {
  if (path.empty()) return {};
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::ostringstream ss;
  ss << in.rdbuf();
  return settings_from_text(ss.str());
}

bool save_settings(const std::string& path, const Settings& s, std::string* error) {
  const auto fail = [&](const std::string& what) {
    if (error) *error = what + ": " + std::strerror(errno);
    return false;
  };
  if (path.empty()) {
    errno = ENOENT;
    return fail("no configuration directory (HOME unset)");
  }
  const fs::path target(path);
  const fs::path dir = target.parent_path();
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    if (error) *error = "cannot create " + dir.string() + ": " + ec.message();
    return false;
  }
  std::string tmp = (dir / (".settings.ini.XXXXXX")).string();
  const int fd = mkstemp(tmp.data());
  if (fd < 0) return fail("cannot create a temporary file in " + dir.string());
  const std::string text = settings_to_text(s);
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      ::close(fd);
      ::unlink(tmp.c_str());
      return fail("cannot write " + tmp);
    }
    done += std::size_t(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    ::unlink(tmp.c_str());
    return fail("cannot flush " + tmp);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    ::unlink(tmp.c_str());
    return fail("cannot rename to " + path);
  }
  if (const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY); dfd >= 0) {
    ::fsync(dfd);  // make the rename itself durable
    ::close(dfd);
  }
  return true;
}

namespace {

std::string recent_entry(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::absolute(path, ec);
  return ec ? path : p.lexically_normal().string();
}

}  // namespace

void remove_recent_file(Settings& s, const std::string& path) {
  const std::string abs = recent_entry(path);
  auto& r = s.recent_files;
  r.erase(std::remove(r.begin(), r.end(), abs), r.end());
}

void add_recent_file(Settings& s, const std::string& path) {
  const std::string abs = recent_entry(path);
  auto& r = s.recent_files;
  r.erase(std::remove(r.begin(), r.end(), abs), r.end());
  r.insert(r.begin(), abs);
  if (r.size() > kMaxRecentFiles) r.resize(kMaxRecentFiles);
}

}  // namespace gyropanel::session
