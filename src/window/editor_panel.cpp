// The side pane right of the panel: a tab bar over the table editor (table_tab.cpp), the
// flight settings (settings_panel.cpp) and the analysis views (analysis_tabs.cpp), and the
// splitter on its left edge.
#include "gyropanel/window/editor_panel.hpp"

#include <algorithm>
#include <cmath>
#include <string>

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

std::string problem_text(const Diagnostic& d, float width_px) {
  const std::string text = (d.severity == Severity::Error ? "error: " : "warning: ") + d.message;
  if (d.file.empty()) return text;
  std::string place;
  if (d.line > 0) place = "line " + std::to_string(d.line) + (d.column > 0 ? ", col " + std::to_string(d.column) : "");
  const std::string head = text + "  (" + (place.empty() ? "" : place + " of ");
  const auto wide = [](const std::string& t) { return ImGui::CalcTextSize(t.c_str()).x; };
  // The path gets what the line has left; cut from the front, it keeps its tail (the file's
  // name). With no room for even that, the place alone.
  const float room = width_px - wide(head + ")");
  std::string path = d.file;
  if (wide(path) > room) {
    std::size_t cut = 0;
    while (cut + 1 < path.size() && wide("..." + path.substr(cut)) > room) ++cut;
    path = "..." + path.substr(cut);
    const std::size_t slash = d.file.find_last_of('/');
    const std::string name = slash == std::string::npos ? d.file : d.file.substr(slash + 1);
    if (path.size() < name.size() + 3 && !place.empty()) return text + "  (" + place + ")";
  }
  return head + path + ")";
}

bool problem_row(const Diagnostic& d) {
  const float w = std::max(40.0f, ImGui::GetContentRegionAvail().x);
  const std::string text = problem_text(d, w);
  const ImVec2 ts = ImGui::CalcTextSize(text.c_str(), nullptr, false, w);
  const ImVec2 pos = ImGui::GetCursorScreenPos();
  const bool clicked = ImGui::Selectable("##problem", false, 0, ImVec2(w, ts.y));
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", format_diagnostic(d).c_str());
  ImGui::GetWindowDrawList()->AddText(ImGui::GetFont(), ImGui::GetFontSize(), pos, ImGui::GetColorU32(ImGuiCol_Text),
                                      text.c_str(), nullptr, w);
  return clicked;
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
