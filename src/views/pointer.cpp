#include "gyropanel/views/pointer.hpp"

#include <algorithm>

#include <imgui_internal.h>  // SetItemUsingMouseWheel

namespace gyropanel::views {

PointerInput pointer_item(const char* id, ImVec2 size_px, ImVec2& min, ImVec2& max) {
  size_px.x = std::max(size_px.x, 1.0f);
  size_px.y = std::max(size_px.y, 1.0f);
  ImGui::InvisibleButton(id, size_px, ImGuiButtonFlags_MouseButtonLeft);
  min = ImGui::GetItemRectMin();
  max = ImGui::GetItemRectMax();
  const ImGuiIO& io = ImGui::GetIO();
  PointerInput in;
  in.pos = io.MousePos;
  in.hovered = ImGui::IsItemHovered();
  in.clicked = ImGui::IsItemClicked(ImGuiMouseButton_Left);
  in.down = ImGui::IsItemActive() && ImGui::IsMouseDown(ImGuiMouseButton_Left);
  in.double_clicked = in.hovered && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left);
  if (in.down) in.drag_delta = io.MouseDelta;
  // The view takes the wheel for zooming; the window must not scroll as well.
  ImGui::SetItemUsingMouseWheel();
  if (in.hovered) in.wheel = io.MouseWheel;
  return in;
}

}  // namespace gyropanel::views
