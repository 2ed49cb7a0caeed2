#pragma once
// The mouse as the views see it. The ImGui wrappers fill a PointerInput from the current
// item; the handlers that turn it into state changes and seek requests are pure functions,
// so they are tested without a window.
#include <imgui.h>

namespace gyropanel::views {

struct PointerInput {
  ImVec2 pos{0, 0};
  bool hovered = false;  // over the view's item
  bool clicked = false;  // left button went down over the item this frame
  bool down = false;     // left button held, the press having started on the item
  bool double_clicked = false;
  ImVec2 drag_delta{0, 0};  // movement since the last frame while down
  float wheel = 0.0f;       // wheel notches this frame, + away from the user
};

// Reserves a size_px item at the ImGui cursor (an invisible button) and reads the mouse
// for it. Returns the item's screen rectangle in min / max. Needs a current window.
PointerInput pointer_item(const char* id, ImVec2 size_px, ImVec2& min, ImVec2& max);

}  // namespace gyropanel::views
