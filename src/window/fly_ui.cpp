// The fly mode's widgets: the control positions, the STALL warning and the flight keys.
#include <imgui.h>

#include <cmath>
#include <cstdio>

#include "gyropanel/model/units.hpp"
#include "gyropanel/window/cockpit.hpp"
#include "gyropanel/window/fly_mode.hpp"

namespace gyropanel::window {
namespace {

// A bar from -1 to 1 (or 0 to 1) with the position marked.
void control_bar(const char* label, double value, bool signed_range, float px) {
  ImGui::TextUnformatted(label);
  ImGui::SameLine(6.0f * px);
  const float fraction = float(signed_range ? (value + 1.0) / 2.0 : value);
  char text[32];
  std::snprintf(text, sizeof text, "%+.2f", value);
  ImGui::ProgressBar(fraction, ImVec2(11.0f * px, 0.0f), text);
}

void flight_keys(Cockpit& app) {
  if (app.fly.show_keys) key_list_window("Flight keys", &app.fly.show_keys, flight_key_help());
}

}  // namespace

void draw_fly_ui(Cockpit& app) {
  draw_gamepad_prefs(app);
  if (!app.fly.active()) return;
  const session::FlySession& f = *app.fly.session;
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + 10.0f, vp->Pos.y + app.menu_height() + 10.0f), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.85f);
  ImGui::Begin("Flying", nullptr,
               ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav);
  const float px = app.display.ui_px();
  control_bar("Aileron", f.controls().aileron, true, px);
  control_bar("Elevator", f.controls().elevator, true, px);
  control_bar("Throttle", f.controls().throttle, false, px);
  ImGui::Text("%.0f kt TAS, bank %.0f deg, %.0f fpm", units::mps_to_kt(f.state().tas_mps),
              units::rad_to_deg(f.state().bank_rad),
              units::mps_to_fpm(f.state().tas_mps * std::sin(f.state().path_angle_rad)));
  if (f.state().stalled) ImGui::TextColored(ImVec4(1.0f, 0.25f, 0.2f, 1.0f), "STALL");
  ImGui::TextDisabled("F1 the flight keys, P stops");
  ImGui::End();
  flight_keys(app);
}

}  // namespace gyropanel::window
