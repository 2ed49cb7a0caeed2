// The side pane right of the panel: a tab bar over the table editor (table_tab.cpp), the
// flight settings (settings_panel.cpp) and the analysis views (analysis_tabs.cpp), and the
// splitter on its left edge.
#include "gyropanel/window/editor_panel.hpp"

#include <algorithm>
#include <cmath>

#include <imgui.h>

#include "gyropanel/window/cockpit.hpp"

namespace gyropanel::window {

void draw_pane_splitter(Cockpit& app, ImVec2 min, ImVec2 max) {
  ImGui::SetNextWindowPos(min);
  ImGui::SetNextWindowSize(ImVec2(max.x - min.x, max.y - min.y));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, ImVec2(1, 1));
  ImGui::Begin("##splitter", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoFocusOnAppearing);
  ImGui::InvisibleButton("##split", ImVec2(max.x - min.x, max.y - min.y));
  const bool active = ImGui::IsItemActive();
  if (ImGui::IsItemHovered() || active) ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);
  if (active) {
    const float ww = ImGui::GetMainViewport()->Size.x;
    app.prefs.settings.side_pane_width =
        int(std::clamp(ww - ImGui::GetIO().MousePos.x, 260.0f, std::max(260.0f, ww - 240.0f)));
  }
  const ImU32 col = active                   ? IM_COL32(255, 170, 30, 255)
                    : ImGui::IsItemHovered() ? IM_COL32(140, 140, 150, 255)
                                             : IM_COL32(60, 62, 68, 255);
  const float cx = std::round((min.x + max.x) * 0.5f);
  ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(cx - 1, min.y), ImVec2(cx + 1, max.y), col);
  ImGui::End();
  ImGui::PopStyleVar(2);
}

void draw_side_pane(Cockpit& app, ImVec2 min, ImVec2 max) {
  ImGui::SetNextWindowPos(min);
  ImGui::SetNextWindowSize(ImVec2(max.x - min.x, max.y - min.y));
  ImGui::Begin("##sidepane", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoFocusOnAppearing);
  if (ImGui::BeginTabBar("##tabs")) {
    const auto tab = [&](const char* name) {
      ImGuiTabItemFlags f = 0;
      if (app.pane_tab_request == name) {
        f |= ImGuiTabItemFlags_SetSelected;
        app.pane_tab_request.clear();
      }
      const bool open = ImGui::BeginTabItem(name, nullptr, f);
      if (open && app.pane_tab_request.empty()) app.prefs.settings.side_pane_tab = name;
      return open;
    };
    if (tab("Table")) {
      draw_table_tab(app);
      ImGui::EndTabItem();
    }
    if (tab("Flight settings")) {
      draw_settings_tab(app);
      ImGui::EndTabItem();
    }
    for (AnalysisView v : analysis_views())
      if (tab(analysis_view_tab(v))) {
        draw_analysis_tab(app, v);
        ImGui::EndTabItem();
      }
    ImGui::EndTabBar();
  }
  ImGui::End();
}

}  // namespace gyropanel::window
