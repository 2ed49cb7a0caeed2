// The path view's 3D panel: ground grid at z = 0 with labelled distances, the path and its
// shadow, drop lines from the maneuver starts, the aircraft with its heading.
#include <algorithm>
#include <cmath>

#include "gyropanel/model/units.hpp"
#include "gyropanel/views/path_view.hpp"
#include "gyropanel/views/path_view_draw.hpp"
#include "gyropanel/views/projection_3d.hpp"

namespace gyropanel::views {
namespace {

using Eigen::Vector3d;

void segment(ImDrawList* dl, const Projection3D& p, const Vector3d& a, const Vector3d& b, ImU32 col, float t) {
  ImVec2 pa, pb;
  if (p.project_segment(a, b, pa, pb)) dl->AddLine(pa, pb, col, t);
}

// A projected polyline, broken wherever it passes behind the near plane.
void polyline_3d(ImDrawList* dl, const Projection3D& p, const std::vector<Vector3d>& pts, ImU32 col, float t) {
  thread_local std::vector<ImVec2> run;
  run.clear();
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    ImVec2 a, b;
    if (!p.project_segment(pts[i], pts[i + 1], a, b)) {
      detail::draw_screen_path(dl, run, col, t);
      run.clear();
      continue;
    }
    // A clipped start means the previous segment ended behind the camera: a new run.
    const bool joined = !run.empty() && std::fabs(run.back().x - a.x) + std::fabs(run.back().y - a.y) < 1e-3f;
    if (!joined) {
      detail::draw_screen_path(dl, run, col, t);
      run.clear();
      run.push_back(a);
    }
    run.push_back(b);
  }
  detail::draw_screen_path(dl, run, col, t);
}

// The ground: a filled plane when its corners are all in front, the grid lines with their
// distances, and which way is north and east at the grid's far edges.
void draw_ground(ImDrawList* dl, const Projection3D& proj, const detail::Grid& g, double per, int decimals,
                 const ViewStyle& style) {
  const Vector3d c00(g.east.lo, g.north.lo, 0), c10(g.east.hi, g.north.lo, 0), c11(g.east.hi, g.north.hi, 0),
      c01(g.east.lo, g.north.hi, 0);
  const auto q0 = proj.project(c00), q1 = proj.project(c10), q2 = proj.project(c11), q3 = proj.project(c01);
  if (q0 && q1 && q2 && q3) dl->AddQuadFilled(*q0, *q1, *q2, *q3, with_alpha(colour::kGround, 140));
  const int n_east = int(std::llround(g.east.span() / g.step_m)),
            n_north = int(std::llround(g.north.span() / g.step_m));
  for (int k = 0; k <= n_east; ++k) {
    const double e = g.east.lo + k * g.step_m;
    segment(dl, proj, {e, g.north.lo, 0}, {e, g.north.hi, 0}, colour::kGrid, 1.0f);
    if (auto p = proj.project(Vector3d(e, g.north.lo, 0)))
      draw_text(dl, style, ImVec2(p->x, p->y + 3.0f), colour::kTextDim, fixed_text(e / per, decimals), 0.5f, 0.0f);
  }
  for (int k = 0; k <= n_north; ++k) {
    const double n = g.north.lo + k * g.step_m;
    segment(dl, proj, {g.east.lo, n, 0}, {g.east.hi, n, 0}, colour::kGrid, 1.0f);
    if (auto p = proj.project(Vector3d(g.east.lo, n, 0)))
      draw_text(dl, style, ImVec2(p->x - 4.0f, p->y), colour::kTextDim, fixed_text(n / per, decimals), 1.0f, 0.5f);
  }
  const double mid_e = 0.5 * (g.east.lo + g.east.hi), mid_n = 0.5 * (g.north.lo + g.north.hi);
  if (auto p = proj.project(Vector3d(mid_e, g.north.hi, 0))) draw_text(dl, style, *p, colour::kNorth, "N", 0.5f, 1.0f);
  if (auto p = proj.project(Vector3d(g.east.hi, mid_n, 0))) draw_text(dl, style, *p, colour::kEast, "E", 0.0f, 0.5f);
}

// The path's shadow on the ground, then the path (flown part bright, the rest dimmed), then
// the recorded fixes.
void draw_paths(ImDrawList* dl, const Projection3D& proj, const PathViewInput& in, const ViewStyle& style) {
  const PathData& d = *in.data;
  const double vs = proj.vertical_scale();
  thread_local std::vector<Vector3d> pts;
  const std::size_t flown = detail::flown_count(d, in.aircraft);
  pts.clear();
  for (const Vec3& p : d.points) pts.emplace_back(p.y, p.x, 0.0);
  polyline_3d(dl, proj, pts, with_alpha(colour::kPath, 45), 1.0f);
  pts.clear();
  for (std::size_t i = 0; i < flown; ++i) pts.push_back(to_scene(d.points[i], vs));
  if (in.aircraft) pts.push_back(to_scene(in.aircraft->position, vs));
  polyline_3d(dl, proj, pts, colour::kPath, style.line_px);
  if (in.aircraft) {
    pts.clear();
    pts.push_back(to_scene(in.aircraft->position, vs));
    for (std::size_t i = flown; i < d.points.size(); ++i) pts.push_back(to_scene(d.points[i], vs));
    polyline_3d(dl, proj, pts, with_alpha(colour::kPath, 80), style.line_px);
  }
  if (in.recorded)
    for (const Vec3& f : *in.recorded)
      if (const std::optional<ImVec2> q = proj.project(to_scene(f, vs)))
        dl->AddCircleFilled(*q, 2.0f, colour::kRecorded, 6);
}

// Maneuver starts, dropped to the ground (those with room for their dot).
void draw_markers(ImDrawList* dl, const Projection3D& proj, const PathData& d, const Rect& r, const ViewStyle& style) {
  MarkerPlacer placer(r);
  for (const PathMarker& m : d.markers) {
    const Vector3d top = to_scene(m.position, proj.vertical_scale()), foot(top.x(), top.y(), 0.0);
    const std::optional<ImVec2> p = proj.project(top);
    if (!p || !detail::draw_marker(dl, style, placer, *p, m.maneuver)) continue;
    ImVec2 a, b;
    if (proj.project_segment(top, foot, a, b))
      draw_dashed_line(dl, a, b, with_alpha(colour::kMarker, 150), 1.0f, 4.0f, 3.0f);
  }
}

// The aircraft: a drop line, and an arrow along its heading in the horizontal plane.
void draw_aircraft(ImDrawList* dl, const Projection3D& proj, const PathViewInput& in) {
  const Vector3d at = to_scene(in.aircraft->position, proj.vertical_scale());
  segment(dl, proj, at, Vector3d(at.x(), at.y(), 0.0), with_alpha(colour::kAircraft, 160), 1.0f);
  const double h = units::deg_to_rad(in.aircraft->heading_deg);
  const Vector3d ahead = at + Vector3d(std::sin(h), std::cos(h), 0.0) * proj.radius() * 0.05;
  const auto p = proj.project(at), q = proj.project(ahead);
  if (p && q)
    detail::draw_aircraft_arrow(dl, *p, ImVec2(q->x - p->x, q->y - p->y), 11.0f);
  else if (p)
    dl->AddCircleFilled(*p, 5.0f, colour::kAircraft);
}

}  // namespace

void draw_3d_view(ImDrawList* dl, const Rect& r, const PathViewInput& in, const PathViewState& state,
                  const ViewStyle& style) {
  const PathData& d = *in.data;
  dl->PushClipRect(r.min, r.max, true);
  dl->AddRectFilled(r.min, r.max, colour::kPlotArea);
  const Projection3D proj = path_projection(in, state, r);
  const double vs = proj.vertical_scale();
  const detail::Grid g = detail::ground_grid(d.extents);
  const double per = metres_per(d.horizontal_unit);
  const int decimals = std::max(0, int(-std::floor(std::log10(g.step_m / per) + 1e-9)));

  draw_ground(dl, proj, g, per, decimals, style);
  draw_paths(dl, proj, in, style);
  draw_markers(dl, proj, d, r, style);
  if (in.aircraft) draw_aircraft(dl, proj, in);

  draw_text(dl, style, ImVec2(r.min.x + 6.0f, r.min.y + 4.0f), colour::kText,
            fit_text(style, "3D view (drag: orbit, wheel: zoom)", r.max.x - r.min.x - 12.0f));
  std::string scale = "grid " + fixed_text(g.step_m / per, decimals) + " " + unit_symbol(d.horizontal_unit);
  if (vs > 1.0001) scale.append(", altitude x").append(fixed_text(vs, 1));
  draw_text(dl, style, ImVec2(r.min.x + 6.0f, r.max.y - 4.0f), colour::kTextDim, scale, 0.0f, 1.0f);
  dl->AddRect(r.min, r.max, colour::kFrame);
  dl->PopClipRect();
}

Projection3D path_projection(const PathViewInput& in, const PathViewState& state, const Rect& r) {
  // Fitted to the flight and its ground grid, so the grid's edges stay in view too.
  Extents e = in.data ? in.data->extents : Extents{};
  const detail::Grid g = detail::ground_grid(e);
  e.y_min_m = g.east.lo;
  e.y_max_m = g.east.hi;
  e.x_min_m = g.north.lo;
  e.x_max_m = g.north.hi;
  return Projection3D(state.camera, e, vertical_scale_of(in), r.min, r.max);
}

}  // namespace gyropanel::views
