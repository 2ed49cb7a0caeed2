// The path view (Figure 13): the 3D projection of known points, the 2D panels' ranges from
// the extents, the thinned path, what the drawn view shows, and the mouse.
#include <gtest/gtest.h>

#include <cmath>

#include "gyropanel/model/aircraft_profile.hpp"
#include "gyropanel/views/path_view.hpp"
#include "gyropanel/views/projection_3d.hpp"
#include "support/draw_probe.hpp"
#include "support/plan_builders.hpp"

namespace gyropanel::views {
namespace {

using testing::any_near;
using testing::bounds;
using testing::ImGuiHarness;
using testing::vertices_with;

Trajectory flight(const std::string& name, int n_p) {
  return Trajectory(test::bundled_flight(name), default_aircraft_profile(), SimOptions{n_p, Integrator::Euler});
}

Extents box(double x0, double x1, double y0, double y1, double z0, double z1) {
  Extents e;
  e.x_min_m = x0, e.x_max_m = x1, e.y_min_m = y0, e.y_max_m = y1, e.z_min_m = z0, e.z_max_m = z1;
  return e;
}

double dist(ImVec2 a, ImVec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

// ---- 3D projection ----------------------------------------------------------------------

TEST(Projection3D, CentreOfTheExtentsMapsToTheViewportCentre) {
  const Extents e = box(-1000, 3000, -500, 1500, 0, 800);
  for (double yaw : {0.0, 37.0, 90.0, -120.0}) {
    OrbitCamera cam;
    cam.yaw_deg = yaw;
    const Projection3D p(cam, e, 1.0, ImVec2(100, 50), ImVec2(900, 650));
    const auto c = p.project(Vec3{1000.0, 500.0, 400.0});  // the box centre (x north, y east)
    ASSERT_TRUE(c) << yaw;
    EXPECT_NEAR(c->x, 500.0f, 1e-3f) << yaw;
    EXPECT_NEAR(c->y, 350.0f, 1e-3f) << yaw;
  }
}

TEST(Projection3D, LookingNorthPutsNorthUpAndEastRight) {
  const Extents e = box(-1000, 1000, -1000, 1000, 0, 0);
  OrbitCamera cam;
  cam.yaw_deg = 0.0;
  cam.pitch_deg = 40.0;
  const Projection3D p(cam, e, 1.0, ImVec2(0, 0), ImVec2(800, 800));
  const ImVec2 c = *p.project(Vec3{0, 0, 0});
  const ImVec2 north = *p.project(Vec3{500, 0, 0}), east = *p.project(Vec3{0, 500, 0});
  const ImVec2 up = *p.project(Vec3{0, 0, 500});
  EXPECT_NEAR(north.x, c.x, 1e-3f);
  EXPECT_LT(north.y, c.y);  // farther away, higher on screen
  EXPECT_GT(east.x, c.x);   // east to the right
  EXPECT_NEAR(east.y, c.y, 1e-3f);
  EXPECT_LT(up.y, c.y);  // up is up
  EXPECT_NEAR(up.x, c.x, 1e-3f);
}

TEST(Projection3D, OrbitYaw90MovesNorthToTheSide) {
  const Extents e = box(-1000, 1000, -1000, 1000, 0, 0);
  OrbitCamera cam;
  cam.yaw_deg = 90.0;  // looking east
  const Projection3D p(cam, e, 1.0, ImVec2(0, 0), ImVec2(800, 800));
  const ImVec2 c = *p.project(Vec3{0, 0, 0});
  const ImVec2 north = *p.project(Vec3{500, 0, 0}), east = *p.project(Vec3{0, 500, 0});
  EXPECT_LT(north.x, c.x - 50.0f);   // north is now on the left...
  EXPECT_NEAR(north.y, c.y, 1e-3f);  // ...at the same depth, so the same height
  EXPECT_NEAR(east.x, c.x, 1e-3f);   // and east is straight ahead
  EXPECT_LT(east.y, c.y);
  // The orbit drag turns the yaw; a drag down raises the camera, within its limits.
  OrbitCamera o;
  o.yaw_deg = 0.0;
  o.orbit(-225.0f, 0.0f);
  EXPECT_NEAR(o.yaw_deg, 90.0, 1e-9);
  o.orbit(0.0f, 1e4f);
  EXPECT_EQ(o.pitch_deg, 89.0);
  o.orbit(0.0f, -1e4f);
  EXPECT_EQ(o.pitch_deg, 0.0);
}

TEST(Projection3D, ZoomingInScalesDistancesOnScreen) {
  const Extents e = box(-1000, 1000, -1000, 1000, 0, 500);
  OrbitCamera cam;
  const Projection3D p1(cam, e, 1.0, ImVec2(0, 0), ImVec2(800, 600));
  cam.zoom_by(5.0f);  // 1.15^5 = 2.01
  EXPECT_NEAR(cam.zoom, std::pow(1.15, 5.0), 1e-12);
  const Projection3D p2(cam, e, 1.0, ImVec2(0, 0), ImVec2(800, 600));
  // A point beside the target, across the line of sight: its offset scales with the zoom.
  const Eigen::Vector3d side = p1.target() + Eigen::Vector3d(std::cos(0.5236), -std::sin(0.5236), 0.0) * 300.0;
  const double d1 = dist(*p1.project(side), p1.centre()), d2 = dist(*p2.project(side), p2.centre());
  EXPECT_NEAR(d2 / d1, cam.zoom, 1e-3);
  EXPECT_EQ(OrbitCamera{}.zoom, 1.0);
  OrbitCamera far;
  far.zoom_by(-100.0f);
  EXPECT_EQ(far.zoom, 0.25);  // clamped
}

TEST(Projection3D, PointsBehindTheCameraAreRejectedAndSegmentsClipped) {
  const Extents e = box(-1000, 1000, -1000, 1000, 0, 0);
  OrbitCamera cam;
  const Projection3D p(cam, e, 1.0, ImVec2(0, 0), ImVec2(800, 800));
  const Eigen::Vector3d forward = (p.target() - p.eye()).normalized();
  const Eigen::Vector3d behind = p.eye() - forward * 100.0;
  EXPECT_FALSE(p.project(behind));
  EXPECT_FALSE(p.project(p.eye()));  // on the camera: not projectable
  ImVec2 a, b;
  EXPECT_FALSE(p.project_segment(behind, p.eye() - forward * 50.0, a, b));  // all behind
  ASSERT_TRUE(p.project_segment(behind, p.target(), a, b));                 // crosses the near plane
  EXPECT_TRUE(std::isfinite(a.x) && std::isfinite(a.y));
  EXPECT_NEAR(b.x, 400.0f, 1e-3f);
  EXPECT_NEAR(b.y, 400.0f, 1e-3f);
  EXPECT_GT(p.to_camera(p.target()).z(), 0.0);
}

TEST(Projection3D, TheWholeFlightFitsTheViewportAtZoomOne) {
  const Trajectory t = flight("flight3.csv", 200);
  const Extents& e = t.summary().extents;
  for (double yaw : {0.0, 45.0, 200.0}) {
    OrbitCamera cam;
    cam.yaw_deg = yaw;
    const double vs = auto_vertical_scale(e);
    const Projection3D p(cam, e, vs, ImVec2(0, 0), ImVec2(640, 480));
    for (const Sample& s : t.samples()) {
      const auto q = p.project(s.position);
      ASSERT_TRUE(q);
      EXPECT_GE(q->x, 0.0f);
      EXPECT_LE(q->x, 640.0f);
      EXPECT_GE(q->y, 0.0f);
      EXPECT_LE(q->y, 480.0f);
    }
  }
  // Exaggeration: a few km of altitude over tens of km becomes a third of the span.
  EXPECT_NEAR(auto_vertical_scale(box(0, 30000, 0, 1000, 0, 2000)), 5.0, 1e-9);
  EXPECT_EQ(auto_vertical_scale(box(0, 1000, 0, 1000, 0, 2000)), 1.0);
  EXPECT_EQ(auto_vertical_scale(box(0, 1000, 0, 1000, 0, 0)), 1.0);
}

// ---- Path data and the 2D panels --------------------------------------------------------

TEST(PathData, ThinnedPathKeepsEverySampleWithinTolerance) {
  const Trajectory t = flight("flight1.csv", 10000);
  const PathData d = make_path_data(t);
  EXPECT_EQ(d.source_samples, t.samples().size());
  EXPECT_LT(d.points.size(), t.samples().size() / 2);
  EXPECT_GT(d.points.size(), 100u);
  ASSERT_EQ(d.points.size(), d.t_s.size());
  // Walk the samples: each lies within tolerance of the last kept point before it.
  std::size_t k = 0;
  for (const Sample& s : t.samples()) {
    while (k + 1 < d.t_s.size() && d.t_s[k + 1] <= s.t_s) ++k;
    const Vec3& p = d.points[k];
    const double gap =
        std::sqrt(std::pow(s.position.x - p.x, 2) + std::pow(s.position.y - p.y, 2) + std::pow(s.position.z - p.z, 2));
    ASSERT_LE(gap, d.tolerance_m) << s.t_s;
  }
  EXPECT_EQ(d.t_s.back(), t.duration_s());  // the end is kept
  ASSERT_EQ(d.markers.size(), 7u);
  EXPECT_EQ(d.markers[0].t_s, 0.0);
  EXPECT_EQ(d.markers[1].maneuver, 2);
  EXPECT_DOUBLE_EQ(d.markers[1].t_s, 150.0);
  EXPECT_EQ(d.horizontal_unit, DistanceUnit::Kilometres);
  EXPECT_EQ(d.altitude_unit, DistanceUnit::Metres);
  EXPECT_EQ(d.flight_name, "flight1.csv");
}

TEST(TopView, NorthUpEastRightEqualScaleAndEverySampleInsideWithMargin) {
  ImGuiHarness h;
  for (const char* name : test::kSeedFlights) {
    const Trajectory t = flight(name, 500);
    const PathData d = make_path_data(t);
    const PlotSpec spec = top_view_spec(d);
    const PlotLayout l = layout_plot(spec, ImVec2(0, 0), ImVec2(700, 500), ViewStyle{});
    EXPECT_NEAR(l.x.px_per_unit(), -l.y.px_per_unit(), 1e-6) << name;  // equal scale, y up
    const ImVec2 o = top_view_point(l, d, Vec3{0, 0, 0});
    EXPECT_LT(top_view_point(l, d, Vec3{1000, 0, 0}).y, o.y) << name;          // north is up
    EXPECT_GT(top_view_point(l, d, Vec3{0, 1000, 0}).x, o.x) << name;          // east is right
    EXPECT_NEAR(top_view_point(l, d, Vec3{0, 0, 3000}).x, o.x, 1e-4) << name;  // altitude: no effect
    for (const Sample& s : t.samples()) {
      const ImVec2 p = top_view_point(l, d, s.position);
      ASSERT_GE(p.x, l.area_min.x + 5.0f) << name;
      ASSERT_LE(p.x, l.area_max.x - 5.0f) << name;
      ASSERT_GE(p.y, l.area_min.y + 5.0f) << name;
      ASSERT_LE(p.y, l.area_max.y - 5.0f) << name;
    }
  }
}

TEST(SideViews, AltitudeUpAndEveryAltitudeInside) {
  ImGuiHarness h;
  const Trajectory t = flight("flight2.csv", 500);
  const PathData d = make_path_data(t);
  for (bool north : {true, false}) {
    const PlotLayout l = layout_plot(side_view_spec(d, north), ImVec2(0, 0), ImVec2(600, 250), ViewStyle{});
    EXPECT_LT(side_view_point(l, d, Vec3{0, 0, 1000}, north).y, side_view_point(l, d, Vec3{0, 0, 0}, north).y);
    EXPECT_LE(l.y.v0(), 0.0);  // the ground is in view
    for (const Sample& s : t.samples()) ASSERT_TRUE(l.in_area(side_view_point(l, d, s.position, north)));
  }
}

TEST(PathLayout, PanelsTileTheViewWithoutOverlap) {
  const PathViewLayout all = layout_path_view(ImVec2(0, 0), ImVec2(1200, 800), kAllPanels);
  ASSERT_TRUE(all.top && all.three_d && all.side_north && all.side_east);
  EXPECT_EQ(all.top->max.x, all.three_d->min.x);
  EXPECT_EQ(all.top->max.y, all.side_north->min.y);
  EXPECT_EQ(all.side_east->max.x, 1200.0f);
  EXPECT_EQ(all.side_east->max.y, 800.0f);
  const PathViewLayout only3d = layout_path_view(ImVec2(0, 0), ImVec2(1200, 800), k3dPanel);
  ASSERT_TRUE(only3d.three_d);
  EXPECT_FALSE(only3d.top || only3d.side_north);
  EXPECT_EQ(only3d.three_d->min.x, 0.0f);
  EXPECT_EQ(only3d.three_d->max.y, 800.0f);
}

// ---- Drawn view -------------------------------------------------------------------------

TEST(PathDraw, TopViewShowsPathMarkersAndTheAircraftWithItsHeading) {
  ImGuiHarness h;
  const Trajectory t = flight("flight1.csv", 2000);
  const PathData d = make_path_data(t);
  PathViewInput in;
  in.data = &d;
  in.panels = kTopPanel;
  in.aircraft = AircraftMark{t.state_at(600.0).position, 90.0, 600.0};  // heading east, for the probe
  ImDrawList* dl = h.fresh_list();
  draw_path_view(dl, ImVec2(0, 0), ImVec2(800, 700), in, PathViewState{});
  const PlotLayout l = layout_plot(top_view_spec(d), ImVec2(0, 0), ImVec2(800, 700), ViewStyle{});
  // The flown path (bright) is inside the map area.
  const auto path = vertices_with(*dl, colour::kPath);
  ASSERT_GT(path.size(), 10u);
  EXPECT_TRUE(bounds(path).inside(l.area_min, l.area_max, 2.0f));
  // A numbered marker at every maneuver start.
  const auto markers = vertices_with(*dl, colour::kMarker);
  for (const PathMarker& m : d.markers)
    EXPECT_TRUE(any_near(markers, top_view_point(l, d, m.position), 5.0f)) << m.maneuver;
  // The aircraft arrow at its position, its tip to the east (screen right).
  const auto plane = vertices_with(*dl, colour::kAircraft);
  ASSERT_GE(plane.size(), 3u);
  const ImVec2 at = top_view_point(l, d, in.aircraft->position);
  EXPECT_TRUE(bounds(plane).inside(ImVec2(at.x - 12, at.y - 12), ImVec2(at.x + 12, at.y + 12)));
  // Tip 11 px ahead, tail 6.6 px behind (less the anti-aliasing inset at the corners).
  EXPECT_NEAR(bounds(plane).max.x - at.x, 10.0f, 1.5f);
  EXPECT_NEAR(at.x - bounds(plane).min.x, 6.0f, 1.0f);
  EXPECT_NEAR(bounds(plane).max.y - at.y, at.y - bounds(plane).min.y, 0.1f);  // symmetric about east
}

TEST(PathDraw, ThreeDViewDrawsInsideItsPanelAndFollowsTheCamera) {
  ImGuiHarness h;
  const Trajectory t = flight("flight2.csv", 1000);
  const PathData d = make_path_data(t);
  PathViewInput in;
  in.data = &d;
  in.panels = k3dPanel;
  PathViewState st;
  ImDrawList* dl = h.fresh_list();
  draw_path_view(dl, ImVec2(0, 0), ImVec2(700, 500), in, st);
  const auto a = vertices_with(*dl, colour::kPath);
  ASSERT_GT(a.size(), 10u);
  EXPECT_TRUE(bounds(a).inside(ImVec2(0, 0), ImVec2(700, 500)));
  // The markers sit where the projection puts them.
  const Projection3D proj = path_projection(in, st, Rect{ImVec2(0, 0), ImVec2(700, 500)});
  const auto markers = vertices_with(*dl, colour::kMarker);
  for (const PathMarker& m : d.markers) EXPECT_TRUE(any_near(markers, *proj.project(m.position), 5.0f));
  // Orbiting moves the drawing.
  st.camera.yaw_deg += 90.0;
  dl = h.fresh_list();
  draw_path_view(dl, ImVec2(0, 0), ImVec2(700, 500), in, st);
  const auto b = vertices_with(*dl, colour::kPath);
  EXPECT_GT(std::fabs(bounds(b).min.x - bounds(a).min.x) + std::fabs(bounds(b).max.y - bounds(a).max.y), 5.0f);
}

TEST(PathPixels, AllPanelsOfTheSeedFlights) {
  ImGuiHarness h;
  for (const char* name : test::kSeedFlights) {
    const Trajectory t = flight(name, 10000);
    const PathData d = make_path_data(t);
    PathViewInput in;
    in.data = &d;
    in.aircraft = aircraft_at(t, t.duration_s() * 0.6);
    ImDrawList* dl = h.fresh_list();
    draw_path_view(dl, ImVec2(0, 0), ImVec2(1280, 800), in, PathViewState{});
    const auto img = testing::rasterize(*dl, h);
    testing::keep_png(img, std::string("path-") + name);
    const PathViewLayout l = layout_path_view(ImVec2(0, 0), ImVec2(1280, 800), kAllPanels);
    for (const auto& r : {*l.top, *l.three_d, *l.side_north, *l.side_east}) {
      EXPECT_GT(img.count(int(r.min.x), int(r.min.y), int(r.max.x), int(r.max.y), colour::kPath, 30), 50) << name;
      EXPECT_GT(img.count(int(r.min.x), int(r.min.y), int(r.max.x), int(r.max.y), colour::kAircraft, 30), 10) << name;
      EXPECT_GT(img.count(int(r.min.x), int(r.min.y), int(r.max.x), int(r.max.y), colour::kMarker, 30), 30) << name;
    }
  }
}

// ---- Mouse ------------------------------------------------------------------------------

TEST(PathInput, ClickNearThePathSeeksDragOrbitsWheelZooms) {
  ImGuiHarness h;
  const Trajectory t = flight("flight1.csv", 1000);
  const PathData d = make_path_data(t);
  PathViewInput in;
  in.data = &d;
  PathViewState st;
  const ImVec2 min(0, 0), max(1200, 800);
  const PathViewLayout l = layout_path_view(min, max, kAllPanels);
  const PlotLayout top = layout_plot(top_view_spec(d), l.top->min, l.top->max, ViewStyle{});

  // Hover a point of the path on the top view, then click it.
  const std::size_t i = d.points.size() / 3;
  PointerInput p;
  p.hovered = true;
  p.pos = top_view_point(top, d, d.points[i]);
  EXPECT_FALSE(handle_path_input(l, p, in, st));
  ASSERT_TRUE(st.hover_point);
  EXPECT_EQ(st.hover_panel, unsigned(kTopPanel));
  p.clicked = p.down = true;
  const auto seek = handle_path_input(l, p, in, st);
  ASSERT_TRUE(seek);
  // The path may cross itself: the seek goes to a point drawn under the pointer.
  EXPECT_LT(dist(top_view_point(top, d, d.points[*st.hover_point]), p.pos), 1.0f);
  EXPECT_EQ(*seek, d.t_s[*st.hover_point]);

  // Far from the path: nothing.
  p = PointerInput{};
  p.hovered = p.clicked = p.down = true;
  p.pos = ImVec2(top.area_min.x + 2, top.area_min.y + 2);
  EXPECT_FALSE(handle_path_input(l, p, in, st));

  // A drag that starts in the 3D panel orbits, even when it leaves the panel.
  const double yaw0 = st.camera.yaw_deg;
  p = PointerInput{};
  p.hovered = p.clicked = p.down = true;
  p.pos = ImVec2(0.5f * (l.three_d->min.x + l.three_d->max.x), 0.5f * (l.three_d->min.y + l.three_d->max.y));
  handle_path_input(l, p, in, st);
  EXPECT_TRUE(st.orbiting);
  p.clicked = false;
  p.drag_delta = ImVec2(-50, 0);
  p.pos = ImVec2(10, 10);  // over the top view now
  EXPECT_FALSE(handle_path_input(l, p, in, st));
  EXPECT_NEAR(st.camera.yaw_deg, yaw0 + 20.0, 1e-9);
  p.down = false;
  handle_path_input(l, p, in, st);
  EXPECT_FALSE(st.orbiting);
  // The wheel over the 3D panel zooms; a double-click there resets the camera.
  p = PointerInput{};
  p.hovered = true;
  p.pos = ImVec2(l.three_d->min.x + 30, l.three_d->min.y + 30);
  p.wheel = 2.0f;
  handle_path_input(l, p, in, st);
  EXPECT_NEAR(st.camera.zoom, 1.15 * 1.15, 1e-12);
  p.wheel = 0.0f;
  p.double_clicked = true;
  handle_path_input(l, p, in, st);
  EXPECT_EQ(st.camera.zoom, 1.0);
  EXPECT_EQ(st.camera.yaw_deg, OrbitCamera{}.yaw_deg);
}

}  // namespace
}  // namespace gyropanel::views
