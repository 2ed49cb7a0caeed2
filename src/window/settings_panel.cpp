// The side pane's tab "Flight settings": the `#! key = value` lines above the table's header,
// one box per setting (its unit in the help under the name), the failures and the wind as lists. A box is
// read when it loses the keyboard (Enter, Tab, a click elsewhere), so typing "1002" is one
// edit, not four; the edit goes through EditorSession like a cell's (undo, recovery, the mark
// of unsaved changes, a new simulation). Values out of range are written all the same: the
// table's validation reports them at FILE:LINE:COL like any cell's problem.
#include <algorithm>
#include <array>
#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "gyropanel/model/diagnostic.hpp"
#include "gyropanel/window/editor_panel.hpp"

namespace gyropanel::window {

namespace {

// As the table's bad cells.
constexpr ImU32 kBadBox = IM_COL32(140, 32, 32, 255);
constexpr ImU32 kBadBoxHovered = IM_COL32(170, 45, 45, 255);
constexpr ImU32 kWarnBox = IM_COL32(120, 95, 20, 255);

// Text wrapped at the tab's right edge in a colour: the help and the problems are long
// ("(vacuum, pitot, static, electrical ...") and the pane may be narrow.
void wrapped_text(const ImVec4& colour, const char* text) {
  ImGui::PushStyleColor(ImGuiCol_Text, colour);
  ImGui::TextWrapped("%s", text);
  ImGui::PopStyleColor();
}
const ImVec4& disabled_colour() { return ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]; }

constexpr SettingKey kTextKeys[] = {
    SettingKey::OriginLat, SettingKey::OriginLon,  SettingKey::FieldElevation, SettingKey::StartTime, SettingKey::Qnh,
    SettingKey::IsaDev,    SettingKey::Kollsman,   SettingKey::Variation,      SettingKey::Dip,       SettingKey::Track,
    SettingKey::Aircraft,  SettingKey::Turbulence, SettingKey::TurbulenceSeed,
};

std::optional<double> read_number(const std::string& text) {
  if (text.empty()) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  while (end && (*end == ' ' || *end == '\t')) ++end;
  if (errno != 0 || !end || *end != '\0') return std::nullopt;
  return v;
}

bool fail(std::string* error, const char* why) {
  *error = why;
  return false;
}

// Puts the box's text into `s`; false (and *error) when it is no value for the key. An empty
// box removes the setting: the flight then uses the default.
bool apply_text(FlightSettings& s, SettingKey key, const std::string& text, std::string* error) {
  FlightEnvironment& env = s.environment;
  const FlightEnvironment defaults;
  if (setting_key_info(key).kind == SettingKind::Text) {  // track, aircraft: the table's check finds a bad one
    text_setting(s, key) = text;
    return true;
  }
  if (key == SettingKey::StartTime) {
    if (text.empty())
      s.start_time_unix_ms.reset();
    else if (const auto t = parse_utc_iso(text))
      s.start_time_unix_ms = *t;
    else
      return fail(error, "not a UTC time like 2026-05-01T09:30:00Z");
    return true;
  }
  const std::optional<double> v = read_number(text);
  if (!text.empty() && !v) return fail(error, "not a number");
  switch (key) {
    case SettingKey::OriginLat: env.origin_lat_deg = v.value_or(defaults.origin_lat_deg); break;
    case SettingKey::OriginLon: env.origin_lon_deg = v.value_or(defaults.origin_lon_deg); break;
    case SettingKey::FieldElevation: env.field_elevation_m = v.value_or(defaults.field_elevation_m); break;
    case SettingKey::Qnh: env.qnh_hpa = v.value_or(defaults.qnh_hpa); break;
    case SettingKey::IsaDev: env.isa_dev_c = v.value_or(defaults.isa_dev_c); break;
    case SettingKey::Kollsman: env.kollsman_hpa = v; break;
    case SettingKey::Variation: env.variation_deg = v; break;
    case SettingKey::Dip: env.dip_deg = v; break;
    case SettingKey::TurbulenceSeed: env.turbulence_seed = v.value_or(defaults.turbulence_seed); break;
    default: break;
  }
  return true;
}

// The box's text read when it loses the keyboard: a new setting, or why it is none.
void read_box(Cockpit& app, const FlightSettings& settings, SettingKey key, const std::string& shown,
              std::optional<std::string>& typing) {
  SettingsPanelState& ui = app.editor_pane.settings_ui;
  const int k = int(key);
  const std::string typed = *std::exchange(typing, std::nullopt);
  if (typed == shown) return;  // nothing typed: the line stays as written
  FlightSettings changed = settings;
  std::string why;
  if (!apply_text(changed, key, typed, &why)) {
    ui.error_key = k;
    ui.error = why + ": \"" + typed + "\"";
    return;
  }
  if (ui.error_key == k) ui.error_key = -1;
  app.editor_pane.editor->set_settings(changed);
}

void setting_box(Cockpit& app, const FlightSettings& settings, SettingKey key) {
  SettingsPanelState& ui = app.editor_pane.settings_ui;
  const int k = int(key);
  const std::vector<std::string> values = setting_values(settings, key);
  std::string shown = values.empty() ? std::string() : values.front();
  std::optional<std::string>& typing = ui.typing[std::size_t(k)];
  std::string& text = typing ? *typing : shown;
  // Marked as a bad cell is: the text typed could not be read, or the table's check finds
  // the value written wrong (out of range).
  const std::optional<SettingProblem> problem = setting_problem(*app.editor_pane.editor, key);
  const bool typed_wrong = ui.error_key == k;
  const bool error = typed_wrong || (problem && problem->error);
  ImGui::PushID(k);
  ImGui::TextUnformatted(setting_key_name(key));
  ImGui::SameLine();
  wrapped_text(disabled_colour(), setting_key_help(key));
  ImGui::SetNextItemWidth(-FLT_MIN);
  if (typed_wrong || problem) {
    ImGui::PushStyleColor(ImGuiCol_FrameBg, error ? kBadBox : kWarnBox);
    ImGui::PushStyleColor(ImGuiCol_FrameBgHovered, kBadBoxHovered);
  }
  ImGui::InputTextWithHint("##v", "default", &text);
  if (typed_wrong || problem) ImGui::PopStyleColor(2);
  if (ImGui::IsItemActivated()) typing = shown;
  if (ImGui::IsItemDeactivated() && typing) read_box(app, settings, key, shown, typing);
  if (ui.error_key == k)
    wrapped_text(kErrorText, ui.error.c_str());
  else if (problem)
    wrapped_text(problem->error ? kErrorText : kWarnText, problem->message.c_str());
  ImGui::PopID();
}

void failures_list(Cockpit& app, const FlightSettings& settings) {
  SettingsPanelState& ui = app.editor_pane.settings_ui;
  ImGui::TextUnformatted("fail");
  ImGui::SameLine();
  wrapped_text(disabled_colour(), setting_key_help(SettingKey::Fail));
  const std::vector<Failure>& failures = settings.environment.failures;
  std::optional<std::size_t> remove;
  for (std::size_t i = 0; i < failures.size(); ++i) {
    ImGui::PushID(int(i));
    ImGui::BulletText("%s from %g s", failure_name(failures[i].kind), failures[i].from_s);
    ImGui::SameLine();
    if (ImGui::SmallButton("Remove")) remove = i;
    ImGui::PopID();
  }
  if (failures.empty()) ImGui::TextDisabled("  none");
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 7.0f);
  ImGui::Combo("##kind", &ui.add_kind, "vacuum\0pitot\0static\0electrical\0");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6.0f);
  ImGui::InputDouble("s##at", &ui.add_at_s, 0.0, 0.0, "%.1f");
  ImGui::SameLine();
  if (ImGui::SmallButton("Now")) ui.add_at_s = std::round(app.replay.clock.time() * 10.0) / 10.0;
  ImGui::SameLine();
  FlightSettings changed = settings;
  if (ImGui::Button("Add failure")) {
    changed.environment.failures.push_back({FailureKind(ui.add_kind), ui.add_at_s});
    app.editor_pane.editor->set_settings(changed);
  } else if (remove) {
    changed.environment.failures.erase(changed.environment.failures.begin() + std::ptrdiff_t(*remove));
    app.editor_pane.editor->set_settings(changed);
  }
}

// The wind lines as a list, as the failures: each layer with its Remove, and a box to add one.
void wind_list(Cockpit& app, const FlightSettings& settings) {
  SettingsPanelState& ui = app.editor_pane.settings_ui;
  ImGui::TextUnformatted("wind");
  ImGui::SameLine();
  ImGui::TextDisabled("%s", setting_key_help(SettingKey::Wind));
  const std::vector<WindLayer>& wind = settings.environment.wind;
  std::optional<std::size_t> remove;
  for (std::size_t i = 0; i < wind.size(); ++i) {
    ImGui::PushID(int(i) + 1000);
    if (wind[i].altitude_ft)
      ImGui::BulletText("from %g deg at %g kt, %g ft", wind[i].from_deg, wind[i].speed_kt, *wind[i].altitude_ft);
    else
      ImGui::BulletText("from %g deg at %g kt, every height", wind[i].from_deg, wind[i].speed_kt);
    ImGui::SameLine();
    if (ImGui::SmallButton("Remove")) remove = i;
    ImGui::PopID();
  }
  if (wind.empty()) ImGui::TextDisabled("  calm");
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 10.0f);
  ImGui::InputTextWithHint("##wind", "270@10 or 270@10@3000", &ui.add_wind);
  ImGui::SameLine();
  FlightSettings changed = settings;
  if (ImGui::Button("Add wind")) {
    const std::optional<WindLayer> layer = parse_wind_spec(ui.add_wind, &ui.wind_error);
    if (layer) {
      ui.wind_error.clear();
      changed.environment.wind.push_back(*layer);
      app.editor_pane.editor->set_settings(changed);
    }
  } else if (remove) {
    changed.environment.wind.erase(changed.environment.wind.begin() + std::ptrdiff_t(*remove));
    app.editor_pane.editor->set_settings(changed);
  }
  if (!ui.wind_error.empty()) ImGui::TextColored(kErrorText, "wind: %s", ui.wind_error.c_str());
}

// The line of the header in the file: the settings' messages are the ones above it.
int header_line(const TableDocument& doc) {
  if (!doc.has_header()) return 1 << 30;
  int line = 1;
  for (char ch : doc.header().leading) line += ch == '\n';
  return line;
}

// The file line of each setting's `#!` line above the header (0: not written there).
std::array<int, kSettingKeyCount> setting_lines(const TableDocument& doc) {
  std::array<int, kSettingKeyCount> lines{};
  if (!doc.has_header()) return lines;
  const std::string& leading = doc.header().leading;
  int line = 1;
  for (std::size_t at = 0; at < leading.size(); ++line) {
    const std::size_t end = std::min(leading.find('\n', at), leading.size());
    const std::string_view text(leading.data() + at, end - at);
    at = end + 1;
    if (!is_setting_line(text)) continue;
    std::string_view body = text.substr(text.find("#!") + 2);
    body = body.substr(0, body.find('='));
    while (!body.empty() && (body.front() == ' ' || body.front() == '\t')) body.remove_prefix(1);
    while (!body.empty() && (body.back() == ' ' || body.back() == '\t')) body.remove_suffix(1);
    if (const std::optional<SettingKey> key = parse_setting_key(body); key && !lines[std::size_t(*key)])
      lines[std::size_t(*key)] = line;
  }
  return lines;
}

// The setting written on `line`, or SettingKey::Fail when it is none of the boxes'.
SettingKey setting_at(const std::array<int, kSettingKeyCount>& lines, int line) {
  for (std::size_t k = 0; k < lines.size(); ++k)
    if (lines[k] == line && SettingKey(k) != SettingKey::Fail) return SettingKey(k);
  return SettingKey::Fail;
}

// The problems with setting lines no box shows (a line that is no setting, a failure's time).
void settings_problems(const EditorSession& ed) {
  const int header = header_line(ed.doc());
  const std::array<int, kSettingKeyCount> boxes = setting_lines(ed.doc());
  for (const CellDiagnostic& d : ed.validation().diagnostics) {
    if (d.diagnostic.line <= 0 || d.diagnostic.line >= header) continue;
    if (std::find(std::begin(kTextKeys), std::end(kTextKeys), setting_at(boxes, d.diagnostic.line)) !=
        std::end(kTextKeys))
      continue;  // under its box
    Diagnostic shown = d.diagnostic;
    shown.message = in_tab_words(shown.message);
    const bool error = d.diagnostic.severity == Severity::Error;
    ImGui::PushStyleColor(ImGuiCol_Text, error ? kErrorText : kWarnText);
    ImGui::TextWrapped("%s", format_diagnostic(shown).c_str());
    ImGui::PopStyleColor();
  }
}

}  // namespace

std::string in_tab_words(const std::string& message) {
  // "(--kollsman, or kollsman_hpa in the file)": the tab has the boxes, not the options.
  std::string out = message;
  for (std::size_t open = out.find("(--"); open != std::string::npos; open = out.find("(--", open + 1)) {
    const std::size_t or_at = out.find(", or ", open);
    const std::size_t close = out.find(" in the file)", open);
    if (or_at == std::string::npos || close == std::string::npos || or_at > close) continue;
    out = out.substr(0, open) + "(the " + out.substr(or_at + 5, close - or_at - 5) + " box)" +
          out.substr(close + std::string(" in the file)").size());
  }
  return out;
}

std::optional<SettingProblem> setting_problem(const EditorSession& ed, SettingKey key) {
  const int line = setting_lines(ed.doc())[std::size_t(key)];
  if (line == 0) return std::nullopt;
  std::optional<SettingProblem> found;
  for (const CellDiagnostic& d : ed.validation().diagnostics) {
    if (d.diagnostic.line != line) continue;
    if (!found) found.emplace();
    if (!found->message.empty()) found->message += "\n";
    found->message += std::string(setting_key_name(key)) + ": " + in_tab_words(d.diagnostic.message);
    found->error = found->error || d.diagnostic.severity == Severity::Error;
  }
  return found;
}

void draw_settings_tab(Cockpit& app) {
  EditorSession& ed = *app.editor_pane.editor;
  const FlightSettings settings = ed.doc().settings();
  ImGui::TextWrapped(
      "Saved in the table as '#! key = value' lines above the header. An empty box "
      "is the default.");
  settings_problems(ed);
  ImGui::BeginChild("##settings");
  for (SettingKey key : kTextKeys) setting_box(app, settings, key);
  ImGui::Separator();
  failures_list(app, settings);
  ImGui::Separator();
  wind_list(app, settings);
  ImGui::EndChild();
}

}  // namespace gyropanel::window
