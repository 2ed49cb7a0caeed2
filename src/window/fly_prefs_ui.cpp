// View > Gamepad...: the dialog of the gamepad preferences (fly_prefs.hpp): per axis a dead-zone
// slider, an invert box, an expo slider and a bar with the device's raw and shaped value.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gyropanel/window/cockpit.hpp"
#include "gyropanel/window/fly_prefs.hpp"

namespace gyropanel::window {
namespace {

// Slider values kept to hundredths, so that settings.ini holds what the dialog showed.
double hundredths(double v) { return std::round(v * 100.0) / 100.0; }

// A bar over the axis's range: the dead zone shaded about the centre, the shaped value filled
// from the centre (from 0 for the throttle) and the raw value as a white tick.
void axis_bar(const GamepadAxisView& a, const AxisShape& shape, bool connected, float width) {
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const float h = ImGui::GetFrameHeight();
  ImGui::Dummy(ImVec2(width, h));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const auto x_of = [&](double v) {
    const double f = a.signed_range ? (v + 1.0) / 2.0 : v;
    return p.x + float(std::clamp(f, 0.0, 1.0)) * width;
  };
  dl->AddRectFilled(p, ImVec2(p.x + width, p.y + h), IM_COL32(40, 42, 47, 255), 3.0f);
  const double dz = shape.dead_zone;
  dl->AddRectFilled(ImVec2(x_of(a.signed_range ? -dz : 0.0), p.y), ImVec2(x_of(dz), p.y + h),
                    IM_COL32(70, 72, 80, 255));
  if (!connected) return;
  const float zero = x_of(0.0), shaped = x_of(a.shaped);
  dl->AddRectFilled(ImVec2(std::min(zero, shaped), p.y + 3.0f), ImVec2(std::max(zero, shaped), p.y + h - 3.0f),
                    IM_COL32(255, 170, 30, 255));
  const float raw = x_of(a.raw);
  dl->AddLine(ImVec2(raw, p.y), ImVec2(raw, p.y + h), IM_COL32(255, 255, 255, 255), 2.0f);
}

void device_line(const GamepadView& v) {
  if (!v.connected) {
    ImGui::TextColored(ImVec4(1.0f, 0.62f, 0.3f, 1.0f), "No gamepad connected (one plugged in is seen at once)");
    return;
  }
  ImGui::Text("%s", v.device.empty() ? "(unnamed device)" : v.device.c_str());
  ImGui::TextDisabled("%s", v.game_controller
                                ? "GameController mapping: left stick aileron and elevator, right trigger throttle"
                                : "Raw joystick (no mapping): axis 0 aileron, 1 elevator, 3 throttle");
}

// One axis's row: its sliders and box (each change applied at once, saved when it is done).
void axis_row(Cockpit& app, GamepadAxisId id, const GamepadAxisView& view, bool connected, float px) {
  GamepadPrefs prefs = gamepad_prefs_of(app.prefs.settings);
  AxisShape shape = gamepad_axis(prefs, id);
  ImGui::PushID(int(id));
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  ImGui::TextUnformatted(gamepad_axis_name(id));
  bool changed = false, done = false;
  const double zero = 0.0, dz_max = 0.95, one = 1.0;
  ImGui::TableNextColumn();
  ImGui::SetNextItemWidth(7.0f * px);
  changed |= ImGui::SliderScalar("##dead", ImGuiDataType_Double, &shape.dead_zone, &zero, &dz_max, "%.2f",
                                 ImGuiSliderFlags_AlwaysClamp);
  done |= ImGui::IsItemDeactivatedAfterEdit();
  ImGui::TableNextColumn();
  if (ImGui::Checkbox("##invert", &shape.invert)) changed = done = true;
  ImGui::TableNextColumn();
  ImGui::SetNextItemWidth(7.0f * px);
  changed |= ImGui::SliderScalar("##expo", ImGuiDataType_Double, &shape.expo, &zero, &one, "%.2f",
                                 ImGuiSliderFlags_AlwaysClamp);
  done |= ImGui::IsItemDeactivatedAfterEdit();
  ImGui::TableNextColumn();
  axis_bar(view, shape, connected, 12.0f * px);
  ImGui::SameLine();
  if (connected)
    ImGui::Text("%+.2f -> %+.2f", view.raw, view.shaped);
  else
    ImGui::TextDisabled("--");
  shape.dead_zone = hundredths(shape.dead_zone);
  shape.expo = hundredths(shape.expo);
  if (changed) set_gamepad_axis(app, id, shape);
  if (done) save_gamepad_prefs(app);
  ImGui::PopID();
}

}  // namespace

void draw_gamepad_prefs(Cockpit& app) {
  GamepadPrefsBox& box = app.fly.prefs;
  if (!box.open) return;
  app.fly.gamepad.update();
  box.shown = gamepad_view(app.fly.gamepad, gamepad_prefs_of(app.prefs.settings));
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + vp->Size.x * 0.5f, vp->Pos.y + vp->Size.y * 0.4f), ImGuiCond_Appearing,
                          ImVec2(0.5f, 0.5f));
  if (!ImGui::Begin(
          "Gamepad", &box.open,
          ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoCollapse)) {
    ImGui::End();
    return;
  }
  const float px = app.display.ui_px();
  device_line(box.shown);
  ImGui::Separator();
  if (ImGui::BeginTable("axes", 5, ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_RowBg)) {
    for (const char* h : {"Axis", "Dead zone", "Invert", "Expo", "Device -> shaped (white: device)"})
      ImGui::TableSetupColumn(h);
    ImGui::TableHeadersRow();
    for (GamepadAxisId id : kGamepadAxes) axis_row(app, id, box.shown.axes[std::size_t(id)], box.shown.connected, px);
    ImGui::EndTable();
  }
  ImGui::TextDisabled("Expo 0 is linear, 1 cubic (finer near the centre). Changes apply at once.");
  if (ImGui::Button("Reset to defaults")) reset_gamepad_prefs(app);
  ImGui::SameLine();
  if (ImGui::Button("Close")) box.open = false;
  if (!box.error.empty()) ImGui::TextColored(ImVec4(1.0f, 0.42f, 0.38f, 1.0f), "%s", box.error.c_str());
  ImGui::End();
}

}  // namespace gyropanel::window
