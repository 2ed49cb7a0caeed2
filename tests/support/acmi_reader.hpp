#pragma once
// A reader of Tacview's ACMI 2.2 text format, written from the format's rules
// (https://www.tacview.net/documentation/acmi/en/) for the export tests: the two header lines,
// global properties of object 0, "#seconds" time frames, "id,Prop=value,..." object lines
// (ids hexadecimal; "\," is a comma inside a value; a backslash at a line's end continues it),
// T=Lon|Lat|Alt[|Roll|Pitch|Yaw] with empty components keeping their last value and
// longitude and latitude relative to ReferenceLongitude / ReferenceLatitude, and
// 0,Event=Type|...|Text events.
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace gyropanel::test {

struct AcmiState {
  double t_s = 0.0;  // the frame's offset from ReferenceTime
  double lon_deg = 0.0, lat_deg = 0.0, alt_m = 0.0, roll_deg = 0.0, pitch_deg = 0.0, yaw_deg = 0.0;
  std::map<std::string, std::string> properties;  // every property as last set, T excluded
};

struct AcmiEvent {
  double t_s = 0.0;
  std::string type;
  std::string text;
};

struct AcmiFile {
  std::string error;  // "" when it was read
  std::map<std::string, std::string> globals;
  std::map<std::string, std::vector<AcmiState>> objects;  // by id: one state per line naming it
  std::vector<AcmiEvent> events;
};

namespace acmi_detail {
// Splits at unescaped commas and unescapes "\,".
inline std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out(1);
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '\\' && i + 1 < line.size()) {
      out.back() += line[++i];
    } else if (line[i] == ',') {
      out.emplace_back();
    } else {
      out.back() += line[i];
    }
  }
  return out;
}
inline std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out(1);
  for (const char c : s) {
    if (c == sep)
      out.emplace_back();
    else
      out.back() += c;
  }
  return out;
}
}  // namespace acmi_detail

inline AcmiFile read_acmi(const std::string& text) {
  AcmiFile file;
  std::vector<std::string> lines;
  {
    std::istringstream in(text);
    std::string line, pending;
    while (std::getline(in, line)) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (!line.empty() && line.back() == '\\') {  // an escaped line break
        line.back() = '\n';
        pending += line;
        continue;
      }
      lines.push_back(pending + line);
      pending.clear();
    }
  }
  if (lines.size() < 2 || lines[0] != "FileType=text/acmi/tacview" || lines[1] != "FileVersion=2.2") {
    file.error = "no ACMI 2.2 text header";
    return file;
  }
  double t_s = 0.0;
  std::map<std::string, AcmiState> current;
  for (std::size_t n = 2; n < lines.size(); ++n) {
    const std::string& line = lines[n];
    if (line.empty() || line.starts_with("//")) continue;
    if (line[0] == '#') {
      t_s = std::stod(line.substr(1));
      continue;
    }
    if (line[0] == '-') continue;  // an object removed
    const std::vector<std::string> f = acmi_detail::fields(line);
    const std::string& id = f[0];
    if (id.empty() || id.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos) {
      file.error = "line " + std::to_string(n + 1) + ": not an object id: " + id;
      return file;
    }
    AcmiState& state = current[id];
    state.t_s = t_s;
    for (std::size_t i = 1; i < f.size(); ++i) {
      const auto eq = f[i].find('=');
      if (eq == std::string::npos) {
        file.error = "line " + std::to_string(n + 1) + ": no '=' in " + f[i];
        return file;
      }
      const std::string name = f[i].substr(0, eq), value = f[i].substr(eq + 1);
      if (id == "0" && name == "Event") {
        const std::vector<std::string> parts = acmi_detail::split(value, '|');
        std::string text = parts.size() > 1 ? parts.back() : "";
        file.events.push_back({t_s, parts[0], text});
      } else if (id == "0") {
        file.globals[name] = value;
      } else if (name == "T") {
        const std::vector<std::string> c = acmi_detail::split(value, '|');
        double* slots[] = {&state.lon_deg,  &state.lat_deg,   &state.alt_m,
                           &state.roll_deg, &state.pitch_deg, &state.yaw_deg};
        if (c.size() != 3 && c.size() != 6) {
          file.error = "line " + std::to_string(n + 1) + ": T has " + std::to_string(c.size()) + " components";
          return file;
        }
        for (std::size_t k = 0; k < c.size(); ++k)
          if (!c[k].empty()) *slots[k] = std::stod(c[k]);
      } else {
        state.properties[name] = value;
      }
    }
    if (id != "0") file.objects[id].push_back(state);
  }
  // Longitude and latitude are relative to the reference point.
  const double ref_lon = file.globals.count("ReferenceLongitude") ? std::stod(file.globals["ReferenceLongitude"]) : 0.0;
  const double ref_lat = file.globals.count("ReferenceLatitude") ? std::stod(file.globals["ReferenceLatitude"]) : 0.0;
  for (auto& [id, states] : file.objects)
    for (AcmiState& s : states) {
      s.lon_deg += ref_lon;
      s.lat_deg += ref_lat;
    }
  return file;
}

}  // namespace gyropanel::test
