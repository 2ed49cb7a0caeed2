// The path view's 2D panels (top view, side views) and the whole view's drawing.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gyropanel/model/units.hpp"
#include "gyropanel/model/wind.hpp"
#include "gyropanel/views/path_view.hpp"
#include "gyropanel/views/path_view_draw.hpp"

namespace gyropanel::views {

namespace detail {

std::size_t flown_count(const PathData& d, const std::optional<AircraftMark>& a) {
  if (!a) return d.points.size();
  return std::size_t(std::upper_bound(d.t_s.begin(), d.t_s.end(), a->t_s) - d.t_s.begin());
}

void draw_screen_path(ImDrawList* dl, const std::vector<ImVec2>& pts, ImU32 col, float thickness) {
  // Consecutive points under half a pixel apart add nothing but vertices.
  thread_local std::vector<ImVec2> merged;
  merged.clear();
  for (const ImVec2& p : pts)
    if (merged.empty() || std::fabs(p.x - merged.back().x) + std::fabs(p.y - merged.back().y) >= 0.5f)
      merged.push_back(p);
  if (merged.size() == 1 && !pts.empty()) merged.push_back(pts.back());
  draw_polyline(dl, merged.data(), int(merged.size()), col, thickness);
}

bool draw_marker(ImDrawList* dl, const ViewStyle& style, MarkerPlacer& placer, ImVec2 p, int maneuver) {
  if (!placer.place_dot(p)) return false;
  dl->AddCircleFilled(p, 4.0f, colour::kMarker);
  dl->AddCircle(p, 4.0f, colour::kBackground, 0, 1.0f);
  const std::string number = std::to_string(maneuver);
  const ImVec2 size = measure_text(style, number);
  // Above right of the dot, else below right, above left, below left: the first that is free.
  const ImVec2 corners[] = {ImVec2(p.x + 5.0f, p.y - 3.0f), ImVec2(p.x + 5.0f, p.y + 3.0f + size.y),
                            ImVec2(p.x - 5.0f - size.x, p.y - 3.0f), ImVec2(p.x - 5.0f - size.x, p.y + 3.0f + size.y)};
  for (const ImVec2 at : corners)  // the text's bottom left
    if (placer.place_label(Rect{ImVec2(at.x, at.y - size.y), ImVec2(at.x + size.x, at.y)})) {
      draw_text(dl, style, at, colour::kMarker, number, 0.0f, 1.0f);
      break;
    }
  return true;
}

void draw_aircraft_arrow(ImDrawList* dl, ImVec2 p, ImVec2 dir, float size) {
  const float len = std::sqrt(dir.x * dir.x + dir.y * dir.y);
  if (len < 1e-6f) {
    dl->AddCircleFilled(p, size * 0.5f, colour::kAircraft);
    return;
  }
  const ImVec2 u(dir.x / len, dir.y / len), n(-u.y, u.x);
  const ImVec2 tip(p.x + u.x * size, p.y + u.y * size);
  const ImVec2 l(p.x - u.x * size * 0.6f + n.x * size * 0.6f, p.y - u.y * size * 0.6f + n.y * size * 0.6f);
  const ImVec2 r(p.x - u.x * size * 0.6f - n.x * size * 0.6f, p.y - u.y * size * 0.6f - n.y * size * 0.6f);
  // Clockwise on screen, as ImGui's anti-aliased fill wants.
  dl->AddTriangleFilled(tip, l, r, colour::kAircraft);
  dl->AddTriangle(tip, l, r, colour::kBackground, 1.0f);
}

std::vector<std::string> point_readout(const PathData& d, std::size_t i) {
  const double per_h = metres_per(d.horizontal_unit), per_a = metres_per(d.altitude_unit);
  const int dh = d.horizontal_unit == DistanceUnit::Kilometres ? 2 : 0;
  const int da = d.altitude_unit == DistanceUnit::Kilometres ? 2 : 0;
  const Vec3& p = d.points[i];
  return {"t = " + fixed_text(d.t_s[i] / units::kSecondsPerMinute, 2) + " min",
          "north " + fixed_text(p.x / per_h, dh) + " " + unit_symbol(d.horizontal_unit),
          "east " + fixed_text(p.y / per_h, dh) + " " + unit_symbol(d.horizontal_unit),
          "altitude " + fixed_text(p.z / per_a, da) + " " + unit_symbol(d.altitude_unit)};
}

void draw_readout_box(ImDrawList* dl, const ViewStyle& style, ImVec2 anchor, const Rect& bounds,
                      const std::vector<std::string>& lines) {
  const float fp = font_px(style), row = std::round(fp * 1.3f), pad = 5.0f;
  float w = 0.0f;
  for (const auto& s : lines) w = std::max(w, measure_text(style, s).x);
  const ImVec2 size(w + 2 * pad, row * float(lines.size()) + 2 * pad);
  ImVec2 m(anchor.x + 12.0f, anchor.y + 12.0f);
  if (m.x + size.x > bounds.max.x) m.x = anchor.x - 12.0f - size.x;
  if (m.y + size.y > bounds.max.y) m.y = anchor.y - 12.0f - size.y;
  m.x = std::max(m.x, bounds.min.x);
  m.y = std::max(m.y, bounds.min.y);
  dl->AddRectFilled(m, ImVec2(m.x + size.x, m.y + size.y), colour::kTooltip);
  dl->AddRect(m, ImVec2(m.x + size.x, m.y + size.y), colour::kGrid);
  for (std::size_t i = 0; i < lines.size(); ++i)
    draw_text(dl, style, ImVec2(m.x + pad, m.y + pad + row * float(i)), colour::kText, lines[i]);
}

// A 2D panel's path, markers, aircraft and hover highlight, through `to_screen`.
template <typename ToScreen>
void draw_2d_contents(ImDrawList* dl, const PlotLayout& l, const PathViewInput& in, const PathViewState& state,
                      const ViewStyle& style, unsigned panel, ToScreen to_screen, bool heading_arrow) {
  const PathData& d = *in.data;
  dl->PushClipRect(l.area_min, l.area_max, true);
  if (in.recorded)
    for (const Vec3& f : *in.recorded) dl->AddCircleFilled(to_screen(f), 2.0f, colour::kRecorded, 6);
  const std::size_t flown = flown_count(d, in.aircraft);
  thread_local std::vector<ImVec2> pts;
  pts.clear();
  for (std::size_t i = 0; i < flown; ++i) pts.push_back(to_screen(d.points[i]));
  if (in.aircraft) pts.push_back(to_screen(in.aircraft->position));
  draw_screen_path(dl, pts, colour::kPath, style.line_px);
  if (in.aircraft) {
    pts.clear();
    pts.push_back(to_screen(in.aircraft->position));
    for (std::size_t i = flown; i < d.points.size(); ++i) pts.push_back(to_screen(d.points[i]));
    draw_screen_path(dl, pts, with_alpha(colour::kPath, 80), style.line_px);
  }
  MarkerPlacer placer(Rect{l.area_min, l.area_max});
  for (const PathMarker& m : d.markers) draw_marker(dl, style, placer, to_screen(m.position), m.maneuver);
  if (in.aircraft) {
    const ImVec2 p = to_screen(in.aircraft->position);
    const double h = units::deg_to_rad(in.aircraft->heading_deg);
    // Screen: east is +x, north is -y.
    if (heading_arrow)
      draw_aircraft_arrow(dl, p, ImVec2(float(std::sin(h)), float(-std::cos(h))), 11.0f);
    else
      dl->AddCircleFilled(p, 5.0f, colour::kAircraft);
  }
  if (state.hover_point && state.hover_panel == panel && *state.hover_point < d.points.size()) {
    const ImVec2 p = to_screen(d.points[*state.hover_point]);
    dl->AddCircle(p, 6.0f, colour::kText, 0, 1.5f);
    draw_readout_box(dl, style, p, Rect{l.area_min, l.area_max}, point_readout(d, *state.hover_point));
  }
  dl->PopClipRect();
}

// The wind at the field: an arrow the way the air moves (north up), its from-direction and speed.
void draw_wind_arrow(ImDrawList* dl, const ViewStyle& style, ImVec2 centre, const WindVector& w) {
  const double speed = std::hypot(w.north_mps, w.east_mps);
  char text[48];
  std::snprintf(text, sizeof text, "wind %03.0f/%.0f kt", wind_from_deg(w), wind_speed_kt(w));
  draw_text(dl, style, ImVec2(centre.x, centre.y + 18.0f), colour::kNorth, text, 0.5f, 0.0f);
  if (speed <= 0.0) return;
  const ImVec2 dir(float(w.east_mps / speed), float(-w.north_mps / speed));  // screen: x east, y south
  const float half = 14.0f;
  const ImVec2 tail(centre.x - dir.x * half, centre.y - dir.y * half),
      tip(centre.x + dir.x * half, centre.y + dir.y * half);
  dl->AddLine(tail, tip, colour::kNorth, 2.0f);
  const ImVec2 side(-dir.y * 5.0f, dir.x * 5.0f);
  dl->AddTriangleFilled(ImVec2(tip.x + dir.x * 4.0f, tip.y + dir.y * 4.0f),
                        ImVec2(tip.x - dir.x * 6.0f + side.x, tip.y - dir.y * 6.0f + side.y),
                        ImVec2(tip.x - dir.x * 6.0f - side.x, tip.y - dir.y * 6.0f - side.y), colour::kNorth);
}

}  // namespace detail

void draw_top_view(ImDrawList* dl, const Rect& r, const PathViewInput& in, const PathViewState& state,
                   const ViewStyle& style) {
  const PathData& d = *in.data;
  const PlotSpec spec = top_view_spec(d);
  const PlotLayout l = layout_plot(spec, r.min, r.max, style);
  draw_plot_frame(dl, l, spec, style);
  if (!l.valid()) return;
  detail::draw_2d_contents(
      dl, l, in, state, style, kTopPanel, [&](const Vec3& p) { return top_view_point(l, d, p); }, true);
  if (in.recorded)
    draw_text(dl, style, ImVec2(l.area_min.x + 6.0f, l.area_max.y - 4.0f), colour::kRecorded,
              "dots: " + std::to_string(in.recorded->size()) + " recorded fixes; line: the fitted table", 0.0f, 1.0f);
  // North arrow in the corner: the map is north up by construction.
  const ImVec2 c(l.area_max.x - 16.0f, l.area_min.y + 26.0f);
  dl->AddTriangleFilled(ImVec2(c.x, c.y - 12.0f), ImVec2(c.x + 5.0f, c.y), ImVec2(c.x - 5.0f, c.y), colour::kNorth);
  draw_text(dl, style, ImVec2(c.x, c.y - 13.0f), colour::kNorth, "N", 0.5f, 1.0f);
  if (d.wind) detail::draw_wind_arrow(dl, style, ImVec2(c.x - 40.0f, c.y + 30.0f), *d.wind);
}

void draw_side_view(ImDrawList* dl, const Rect& r, const PathViewInput& in, const PathViewState& state,
                    const ViewStyle& style, bool against_north) {
  const PathData& d = *in.data;
  const PlotSpec spec = side_view_spec(d, against_north);
  const PlotLayout l = layout_plot(spec, r.min, r.max, style);
  draw_plot_frame(dl, l, spec, style);
  if (!l.valid()) return;
  detail::draw_2d_contents(
      dl, l, in, state, style, against_north ? kSideNorthPanel : kSideEastPanel,
      [&](const Vec3& p) { return side_view_point(l, d, p, against_north); }, false);
}

void draw_path_view(ImDrawList* dl, ImVec2 min, ImVec2 max, const PathViewInput& in, const PathViewState& state,
                    const ViewStyle& style) {
  dl->PushClipRect(min, max, true);
  dl->AddRectFilled(min, max, colour::kBackground);
  if (!in.data || in.data->points.empty()) {
    draw_text(dl, style, ImVec2(0.5f * (min.x + max.x), 0.5f * (min.y + max.y)), colour::kTextDim, "no flight", 0.5f,
              0.5f);
    dl->PopClipRect();
    return;
  }
  const PathViewLayout l = layout_path_view(min, max, in.panels);
  if (l.top) draw_top_view(dl, *l.top, in, state, style);
  if (l.three_d) draw_3d_view(dl, *l.three_d, in, state, style);
  if (l.side_north) draw_side_view(dl, *l.side_north, in, state, style, true);
  if (l.side_east) draw_side_view(dl, *l.side_east, in, state, style, false);
  dl->PopClipRect();
}

}  // namespace gyropanel::views
