// The cockpit's widgets: menu bar, replay bar with the timeline, help overlay, Open dialog.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include <SDL.h>
#include <imgui.h>

#include "gyropanel/model/embedded.hpp"
#include "gyropanel/window/cockpit.hpp"
#include "gyropanel/window/editor_panel.hpp"
#include "gyropanel/window/lesson_ui.hpp"
#include "gyropanel/window/path_box.hpp"

namespace gyropanel::window {

namespace {

constexpr const char* kOpenPopup = "Open flight table";
constexpr const char* kErrorPopup = "Problem";

float frame_h(float ui_px) { return ui_px + 2.0f * ImGui::GetStyle().FramePadding.y; }
float timeline_h(float ui_px) { return std::round(ui_px * 2.2f); }

// Seconds to the nearest sample: the timeline and the labels speak in MM:SS.d
std::string clock_label(double t) {
  char buf[32];
  const int m = int(t / 60.0);
  std::snprintf(buf, sizeof buf, "%02d:%04.1f", m, t - 60.0 * m);
  return buf;
}

void timeline(Cockpit& app, float height) {
  const FlightSession& s = *app.replay.session;
  const double dur = std::max(1e-9, s.duration_s());
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const float w = ImGui::GetContentRegionAvail().x;
  ImGui::InvisibleButton("##timeline", ImVec2(w, height));
  const bool hovered = ImGui::IsItemHovered();
  const float pad = ImGui::GetFontSize() * 0.6f;
  const float x0 = p.x + pad, x1 = p.x + w - pad;
  const auto x_of = [&](double t) { return x0 + float(t / dur) * (x1 - x0); };
  const auto t_of = [&](float x) { return std::clamp(double((x - x0) / (x1 - x0)) * dur, 0.0, dur); };
  if (ImGui::IsItemActive()) app.replay.clock.seek(t_of(ImGui::GetIO().MousePos.x));  // scrub

  const float track_y = p.y + height * 0.68f;
  dl->AddRectFilled(ImVec2(p.x, p.y), ImVec2(p.x + w, p.y + height), IM_COL32(25, 26, 29, 255), 4.0f);
  dl->AddRectFilled(ImVec2(x0, track_y - 3), ImVec2(x1, track_y + 3), IM_COL32(70, 72, 78, 255), 3.0f);
  dl->AddRectFilled(ImVec2(x0, track_y - 3), ImVec2(x_of(app.replay.clock.time()), track_y + 3),
                    IM_COL32(255, 170, 30, 255), 3.0f);
  // A tick and a label for each maneuver.
  const int n = s.plan().maneuver_count();
  const float label_y = p.y + 1.0f;
  float last_tick_x = -1e9f;
  for (int m = 1; m <= n; ++m) {
    const float x = x_of(s.maneuver_start_s(m));
    if (x - last_tick_x < 6.0f) continue;  // a thousand maneuvers: not a solid bar of ticks
    last_tick_x = x;
    dl->AddLine(ImVec2(x, track_y - height * 0.25f), ImVec2(x, track_y + 5), IM_COL32(220, 220, 220, 255), 1.5f);
    char label[16];
    std::snprintf(label, sizeof label, "%d", m);
    const float next_x = x_of(s.maneuver_start_s(m + 1));
    if (next_x - x > ImGui::CalcTextSize(label).x + 4)
      dl->AddText(ImVec2(x + 3, label_y), IM_COL32(220, 220, 220, 255), label);
  }
  // The play head.
  const float hx = x_of(app.replay.clock.time());
  dl->AddTriangleFilled(ImVec2(hx - 6, track_y - 11), ImVec2(hx + 6, track_y - 11), ImVec2(hx, track_y - 2),
                        IM_COL32(255, 255, 255, 255));
  if (hovered) {
    const double t = t_of(ImGui::GetIO().MousePos.x);
    const int m = s.trajectory->state_at(t).maneuver;
    const auto& ms = s.plan().maneuvers;
    ImGui::BeginTooltip();
    ImGui::Text("%s  maneuver %d", clock_label(t).c_str(), m);
    if (m >= 0 && std::size_t(m) < ms.size() && !ms[std::size_t(m)].note.empty())
      ImGui::TextUnformatted(ms[std::size_t(m)].note.c_str());
    ImGui::EndTooltip();
  }
}

void replay_bar(Cockpit& app) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  const float h = app.controls_height();
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x, vp->Pos.y + vp->Size.y - h));
  ImGui::SetNextWindowSize(ImVec2(vp->Size.x, h));
  ImGui::Begin("##replay", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoFocusOnAppearing);
  timeline(app, timeline_h(app.display.ui_px()));
  ReplayClock& c = app.replay.clock;
  if (ImGui::Button("|<")) c.seek(0.0);
  ImGui::SameLine();
  if (ImGui::Button("<")) c.step(-1);
  ImGui::SameLine();
  if (ImGui::Button(c.playing() ? "Pause" : " Play ", ImVec2(ImGui::GetFontSize() * 4.0f, 0))) c.toggle();
  ImGui::SameLine();
  if (ImGui::Button(">")) c.step(1);
  ImGui::SameLine();
  if (ImGui::Button(">|")) c.seek(c.duration());
  ImGui::SameLine();
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 5.0f);
  if (ImGui::BeginCombo("##speed", speed_label(c.speed(), c.as_fast_as_possible()))) {
    for (double s : ReplayClock::kSpeeds) {
      const bool max = s == 0;
      const bool selected = max ? c.as_fast_as_possible() : (!c.as_fast_as_possible() && s == c.speed());
      if (ImGui::Selectable(speed_label(s, max), selected)) {
        if (max)
          c.set_as_fast_as_possible(true);
        else
          c.set_speed(s);
      }
    }
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  bool loop = c.loop();
  if (ImGui::Checkbox("Loop", &loop)) c.set_loop(loop);
  ImGui::SameLine();
  const FlightSession& s = *app.replay.session;
  const int cur = s.trajectory->state_at(c.time()).maneuver;
  char preview[48];
  // The box is as wide as its widest text (the count over itself) plus the combo's arrow, so
  // "Maneuver 15 / 19" never runs out of it.
  std::snprintf(preview, sizeof preview, "Maneuver %d / %d", s.plan().maneuver_count(), s.plan().maneuver_count());
  ImGui::SetNextItemWidth(ImGui::CalcTextSize(preview).x + ImGui::GetStyle().FramePadding.x * 2.0f +
                          ImGui::GetFrameHeight());
  std::snprintf(preview, sizeof preview, "Maneuver %d / %d", cur, s.plan().maneuver_count());
  if (ImGui::BeginCombo("##maneuver", preview)) {
    for (int m = 1; m <= s.plan().maneuver_count(); ++m) {
      const auto& man = s.plan().maneuvers[std::size_t(m)];
      char item[160];
      std::snprintf(item, sizeof item, "%d  at %s  %s", m, clock_label(s.maneuver_start_s(m)).c_str(),
                    man.note.c_str());
      if (ImGui::Selectable(item, m == cur)) c.seek(s.maneuver_start_s(m));
    }
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  ImGui::Text("%s / %s", clock_label(c.time()).c_str(), clock_label(c.duration()).c_str());
  ImGui::SameLine();
  ImGui::TextDisabled("  F1: keys");
  ImGui::End();
}

// What the instructor sets and the trainee does not see on the panel: failures, written into
// the table as `#! fail` lines at the replay's time.
void instructor_menu(Cockpit& app) {
  if (!ImGui::BeginMenu("Instructor")) return;
  for (int k = 0; k < kFailureKindCount; ++k) {
    const auto kind = FailureKind(k);
    const std::string item = std::string("Fail ") + failure_name(kind) + " now";
    if (ImGui::MenuItem(item.c_str())) app.fail_now(kind);
  }
  const std::vector<Failure>& set = app.editor_pane.editor->doc().settings().environment.failures;
  if (ImGui::MenuItem("Clear failures", nullptr, false, !set.empty())) app.clear_failures();
  ImGui::Separator();
  const FailureMask active = app.replay.session->instruments->readings_at(app.replay.clock.time()).failures;
  ImGui::TextDisabled("Failed now: %s", active ? failure_list_text(active).c_str() : "none");
  for (const Failure& f : set) ImGui::TextDisabled("  %s from %s", failure_name(f.kind), clock_label(f.from_s).c_str());
  instructor_lesson_items(app);
  ImGui::EndMenu();
}

// View -> Compass face: the wet compass with real instruments (automatic), or either face.
void compass_face_menu(gauges::CompassFace& face) {
  if (!ImGui::BeginMenu("Compass face")) return;
  if (ImGui::MenuItem("Automatic (wet compass with real instruments)", nullptr, face == gauges::CompassFace::Automatic))
    face = gauges::CompassFace::Automatic;
  if (ImGui::MenuItem("Wet compass", nullptr, face == gauges::CompassFace::Wet)) face = gauges::CompassFace::Wet;
  if (ImGui::MenuItem("Seed's compass face", nullptr, face == gauges::CompassFace::Seed))
    face = gauges::CompassFace::Seed;
  ImGui::EndMenu();
}

void file_menu(Cockpit& app) {
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open...", "Ctrl+O")) app.dialogs.open.requested = true;
    if (ImGui::BeginMenu("Open recent", !app.prefs.settings.recent_files.empty())) {
      std::string chosen;
      for (const auto& f : app.prefs.settings.recent_files)
        if (ImGui::MenuItem(f.c_str())) chosen = f;
      ImGui::Separator();
      if (ImGui::MenuItem("Clear the list")) app.prefs.settings.recent_files.clear();
      ImGui::EndMenu();
      if (!chosen.empty()) app.guarded({Cockpit::Step::Open, chosen});
    }
    if (ImGui::BeginMenu("Built-in flights")) {
      for (std::string_view name : embedded_file_names())
        if (name.size() > 4 && name.substr(name.size() - 4) == ".csv" && ImGui::MenuItem(std::string(name).c_str()))
          app.guarded({Cockpit::Step::OpenBuiltin, std::string(name), false});
      ImGui::EndMenu();
    }
    if (ImGui::MenuItem("New flight from a template", "Ctrl+N")) app.guarded({Cockpit::Step::New});
    ImGui::Separator();
    if (ImGui::MenuItem("Save", "Ctrl+S")) app.save();
    if (ImGui::MenuItem("Save As...", "Ctrl+Shift+S")) {
      app.dialogs.save_as.then = {};
      app.dialogs.save_as.requested = true;
    }
    if (ImGui::MenuItem("Export...")) app.dialogs.export_box.requested = true;
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) app.request_quit();
    ImGui::EndMenu();
  }
}

void view_menu(Cockpit& app) {
  if (ImGui::BeginMenu("View")) {
    if (ImGui::MenuItem("Aviation units (kt, ft, fpm, hPa)", "U", app.prefs.units == gauges::UnitSystem::Aviation))
      app.set_units(gauges::UnitSystem::Aviation);
    if (ImGui::MenuItem("SI units (km/h, m, m/s)", "U", app.prefs.units == gauges::UnitSystem::Si))
      app.set_units(gauges::UnitSystem::Si);
    ImGui::Separator();
    ImGui::MenuItem("Replay bar", nullptr, &app.prefs.settings.show_controls);
    ImGui::MenuItem("Editor and analysis pane", "E, Ctrl+E", &app.prefs.settings.show_side_pane);
    if (ImGui::MenuItem("Fullscreen", "F", app.display.fullscreen)) app.display.toggle_fullscreen();
    if (ImGui::MenuItem("Gamepad...")) open_gamepad_prefs(app);
    ImGui::Separator();
    const bool real = app.editor_pane.editor->instrument_setup().mode == InstrumentMode::Real;
    if (ImGui::MenuItem("Real instruments", "I", real)) app.toggle_instrument_mode();
    readouts_menu_item(app);
    compass_face_menu(app.display.painter->compass_face);
    ImGui::EndMenu();
  }
}

void menu_bar(Cockpit& app) {
  if (!ImGui::BeginMainMenuBar()) return;
  file_menu(app);
  if (ImGui::BeginMenu("Edit")) {
    const EditHistory& h = app.editor_pane.editor->history();
    const std::string undo = h.can_undo() ? "Undo " + h.undo_label() : std::string("Undo");
    const std::string redo = h.can_redo() ? "Redo " + h.redo_label() : std::string("Redo");
    if (ImGui::MenuItem(undo.c_str(), "Ctrl+Z", false, h.can_undo())) app.undo();
    if (ImGui::MenuItem(redo.c_str(), "Ctrl+Shift+Z", false, h.can_redo())) app.redo();
    ImGui::Separator();
    if (ImGui::MenuItem("Edit the table", "E",
                        app.prefs.settings.show_side_pane && app.prefs.settings.side_pane_tab == "Table")) {
      app.prefs.settings.show_side_pane = true;
      app.pane_tab_request = "Table";
    }
    ImGui::EndMenu();
  }
  view_menu(app);
  lessons_menu(app);
  instructor_menu(app);
  if (ImGui::BeginMenu("Help")) {
    if (ImGui::MenuItem("Keyboard shortcuts", "F1")) app.dialogs.show_help = true;
    ImGui::EndMenu();
  }
  // The table being edited, with a mark while it has unsaved changes (ASCII: the UI font),
  // and what the panel flies instead while it cannot fly.
  const std::string note = app.lesson_pane.run ? std::string() : app.not_flown_note();
  const EditorSession& ed = *app.editor_pane.editor;
  const std::string title = app.lesson_pane.run ? "Lesson: " + app.lesson_pane.run->lesson().title
                            : note.empty()      ? ed.name() + (ed.dirty() ? " *" : "")
                                                : note;
  ImGui::SameLine(ImGui::GetWindowWidth() - ImGui::CalcTextSize(title.c_str()).x - 20);
  if (note.empty())
    ImGui::TextDisabled("%s", title.c_str());
  else
    ImGui::TextColored(ImVec4(1.0f, 0.42f, 0.38f, 1.0f), "%s", title.c_str());
  ImGui::EndMainMenuBar();
}

void help_overlay(Cockpit& app) {
  if (!app.dialogs.show_help) return;
  key_list_window(
      "Keyboard shortcuts", &app.dialogs.show_help, shortcut_help(),
      "Drop a CSV table or a lesson (.toml) on the window to open it, a GPX, IGC, KML or ACMI track to import it.");
}

void open_dialog(Cockpit& app) {
  if (app.dialogs.open.requested) {
    app.dialogs.open.requested = false;
    app.dialogs.open.completion = {};
    ImGui::OpenPopup(kOpenPopup);
  }
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + vp->Size.x * 0.5f, vp->Pos.y + vp->Size.y * 0.35f), ImGuiCond_Appearing,
                          ImVec2(0.5f, 0.5f));
  if (!ImGui::BeginPopupModal(kOpenPopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::TextUnformatted(
      "Path of a maneuver table, a lesson (.toml), or a GPX, IGC, KML or ACMI track to import (Tab completes):");
  bool go = path_box(app.dialogs.open.path, app.dialogs.open.completion, 12, kOpenFileTypes);
  if (!app.prefs.settings.recent_files.empty()) {
    ImGui::Separator();
    ImGui::TextUnformatted("Recent files:");
    for (const auto& f : app.prefs.settings.recent_files)
      if (ImGui::Selectable(f.c_str())) {
        app.dialogs.open.path = f;
        go = true;
      }
  }
  ImGui::Separator();
  if (ImGui::Button("Open")) go = true;
  ImGui::SameLine();
  const bool cancel = ImGui::Button("Cancel") || app.dialogs.escape_pressed();
  if (go && !app.dialogs.open.path.empty()) {
    ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    app.guarded({Cockpit::Step::Open, app.dialogs.open.path});
    return;
  }
  if (cancel) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

void error_dialog(Cockpit& app) {
  if (app.dialogs.error.requested && !ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId)) {
    app.dialogs.error.requested = false;
    ImGui::OpenPopup(kErrorPopup);
  }
  if (!ImGui::BeginPopupModal(kErrorPopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::TextUnformatted(app.dialogs.error.title.c_str());
  ImGui::Separator();
  for (const auto& l : app.dialogs.error.lines) ImGui::TextUnformatted(l.c_str());
  if (ImGui::Button("OK") || app.dialogs.escape_pressed() || app.dialogs.enter_pressed()) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

// A line of text in a dark box over the panel, its top left corner at `at`.
void label_over_panel(const Cockpit& app, ImVec2 at, const std::string& text, ImU32 colour) {
  const float pad = std::round(4.0f * app.display.ui_scale);
  const ImVec2 size = ImGui::CalcTextSize(text.c_str());
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  dl->AddRectFilled(ImVec2(at.x - pad, at.y - pad), ImVec2(at.x + size.x + pad, at.y + size.y + pad),
                    IM_COL32(20, 20, 22, 220), pad);
  dl->AddText(at, colour, text.c_str());
}

// The editor's status line ("Altimeter set to 1002 hPa") over the panel's bottom left corner
// while the pane that shows it is closed or on another tab: a knob turned is always answered.
void status_over_panel(const Cockpit& app) {
  const EditorPane& pane = app.editor_pane;
  if (pane.status.empty() || ImGui::GetTime() >= pane.status_until) return;
  if (app.prefs.settings.show_side_pane && app.prefs.settings.side_pane_tab == "Table") return;
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  const float pad = std::round(4.0f * app.display.ui_scale);
  const float h = ImGui::CalcTextSize(pane.status.c_str()).y;
  label_over_panel(app, ImVec2(vp->Pos.x + 2.0f * pad, vp->Pos.y + vp->Size.y - app.controls_height() - h - 2.0f * pad),
                   pane.status, IM_COL32(235, 235, 235, 255));
}

// Over the panel's top left corner while the table open cannot fly: which flight it shows.
void not_flown_over_panel(const Cockpit& app) {
  const std::string note = app.lesson_pane.run ? std::string() : app.not_flown_note();
  if (note.empty()) return;
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  const float pad = std::round(4.0f * app.display.ui_scale);
  label_over_panel(app, ImVec2(vp->Pos.x + 2.0f * pad, vp->Pos.y + app.menu_height() + 2.0f * pad), note,
                   IM_COL32(255, 107, 97, 255));
}

}  // namespace

void key_list_window(const char* title, bool* open, const std::vector<ShortcutHelp>& keys, const char* footer) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + vp->Size.x * 0.5f, vp->Pos.y + vp->Size.y * 0.45f), ImGuiCond_Always,
                          ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowBgAlpha(0.92f);
  ImGui::Begin(title, open,
               ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoCollapse);
  if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg)) {
    for (const ShortcutHelp& k : keys) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(k.keys);
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(k.what);
    }
    ImGui::EndTable();
  }
  if (footer) ImGui::TextDisabled("%s", footer);
  ImGui::End();
}

float Cockpit::menu_height() const { return frame_h(display.ui_px()); }

float Cockpit::controls_height() const {
  if (!prefs.settings.show_controls) return 0.0f;
  const ImGuiStyle& st = ImGui::GetStyle();
  return timeline_h(display.ui_px()) + frame_h(display.ui_px()) + st.ItemSpacing.y + 2.0f * st.WindowPadding.y;
}

void Cockpit::draw_ui() {
  menu_bar(*this);
  if (prefs.settings.show_controls) replay_bar(*this);
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  if (const float pane = side_pane_width(vp->Size.x); pane > 0) {
    const float splitter = std::round(8.0f * display.ui_scale);
    const float top = vp->Pos.y + menu_height(), bottom = vp->Pos.y + vp->Size.y - controls_height();
    const float x0 = vp->Pos.x + vp->Size.x - pane;
    draw_pane_splitter(*this, ImVec2(x0, top), ImVec2(x0 + splitter, bottom));
    draw_side_pane(*this, ImVec2(x0 + splitter, top), ImVec2(vp->Pos.x + vp->Size.x, bottom));
  }
  status_over_panel(*this);
  not_flown_over_panel(*this);
  help_overlay(*this);
  open_dialog(*this);
  draw_editor_dialogs(*this);
  export_dialog(*this);
  draw_lesson_windows(*this);
  error_dialog(*this);
}

}  // namespace gyropanel::window
