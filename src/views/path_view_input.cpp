// The path view and the mouse: orbit and zoom in 3D, hover and click-to-seek on the 2D panels.
#include <cmath>
#include <limits>

#include "gyropanel/views/path_view.hpp"

namespace gyropanel::views {
namespace {

constexpr float kPickRadiusPx = 24.0f;  // how near the path a click must be to seek

template <typename ToScreen>
std::optional<std::size_t> nearest_point(const PathData& d, ImVec2 at, ToScreen to_screen, float max_px) {
  std::optional<std::size_t> best;
  float best_d2 = max_px * max_px;
  for (std::size_t i = 0; i < d.points.size(); ++i) {
    const ImVec2 p = to_screen(d.points[i]);
    const float dx = p.x - at.x, dy = p.y - at.y, d2 = dx * dx + dy * dy;
    if (d2 <= best_d2) {
      best_d2 = d2;
      best = i;
    }
  }
  return best;
}

}  // namespace

std::optional<double> handle_path_input(const PathViewLayout& l, const PointerInput& p, const PathViewInput& in,
                                        PathViewState& st, const ViewStyle& style) {
  st.hover_point.reset();
  st.hover_panel = 0;
  if (!in.data || in.data->points.empty()) {
    st.orbiting = false;
    return std::nullopt;
  }
  const PathData& d = *in.data;

  // 3D: a drag that starts in the panel orbits until the button is released, wherever the
  // pointer goes meanwhile.
  const bool over_3d = l.three_d && l.three_d->contains(p.pos);
  if (p.clicked && over_3d) st.orbiting = true;
  if (!p.down) st.orbiting = false;
  if (st.orbiting) st.camera.orbit(p.drag_delta.x, p.drag_delta.y);
  if (p.hovered && over_3d) {
    if (p.wheel != 0.0f) st.camera.zoom_by(p.wheel);
    if (p.double_clicked) st.camera = OrbitCamera{};
    return std::nullopt;
  }
  if (!p.hovered || st.orbiting) return std::nullopt;

  // 2D panels: the path point nearest the pointer; clicking (or scrubbing) seeks to it.
  struct Panel {
    const std::optional<Rect>* rect;
    unsigned id;
  };
  for (const Panel& panel :
       {Panel{&l.top, kTopPanel}, Panel{&l.side_north, kSideNorthPanel}, Panel{&l.side_east, kSideEastPanel}}) {
    if (!*panel.rect || !(*panel.rect)->contains(p.pos)) continue;
    const bool top = panel.id == kTopPanel, north = panel.id == kSideNorthPanel;
    const PlotSpec spec = top ? top_view_spec(d) : side_view_spec(d, north);
    const PlotLayout pl = layout_plot(spec, (*panel.rect)->min, (*panel.rect)->max, style);
    if (!pl.in_area(p.pos)) return std::nullopt;
    const auto i = top ? nearest_point(
                             d, p.pos, [&](const Vec3& v) { return top_view_point(pl, d, v); }, kPickRadiusPx)
                       : nearest_point(
                             d, p.pos, [&](const Vec3& v) { return side_view_point(pl, d, v, north); }, kPickRadiusPx);
    if (!i) return std::nullopt;
    st.hover_point = *i;
    st.hover_panel = panel.id;
    if (p.clicked || p.down) return d.t_s[*i];
    return std::nullopt;
  }
  return std::nullopt;
}

std::optional<double> path_view_widget(const char* id, ImVec2 size_px, const PathViewInput& in, PathViewState& state,
                                       const ViewStyle& style) {
  ImVec2 min, max;
  const PointerInput pointer = pointer_item(id, size_px, min, max);
  const auto seek = handle_path_input(layout_path_view(min, max, in.panels), pointer, in, state, style);
  draw_path_view(ImGui::GetWindowDrawList(), min, max, in, state, style);
  return seek;
}

}  // namespace gyropanel::views
