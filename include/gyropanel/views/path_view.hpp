#pragma once
// The aircraft path (the seed's Figure 13): a top view (north up, east right, equal scale),
// side views of altitude against north and against east, and a 3D view that orbits with the
// mouse and zooms with the wheel; all fitted to the flight's extents (Eqs 19-21), with a
// labelled ground grid, numbered maneuver starts and the aircraft with its heading.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <imgui.h>

#include "gyropanel/views/camera.hpp"
#include "gyropanel/views/plot.hpp"
#include "gyropanel/views/pointer.hpp"
#include "gyropanel/views/trajectory_series.hpp"

namespace gyropanel::views {

struct PathMarker {
  int maneuver = 0;  // 1 ... N
  double t_s = 0.0;  // its start
  Vec3 position;
};

// What the path view draws, built once per trajectory.
struct PathData {
  std::string flight_name;
  Extents extents;           // of every sample (Eqs 19-21), metres
  std::vector<Vec3> points;  // the samples, thinned: no sample lies farther than
  std::vector<double> t_s;   //   `tolerance_m` from the polyline; time of each point
  double tolerance_m = 0.0;
  std::size_t source_samples = 0;
  std::vector<PathMarker> markers;  // maneuver starts
  double duration_s = 0.0;
  DistanceUnit horizontal_unit = DistanceUnit::Metres;  // ground distances
  DistanceUnit altitude_unit = DistanceUnit::Metres;
  std::optional<WindVector> wind;  // at the field, when the flight has a wind setting (drawn as an arrow)
};

// tolerance_fraction of the flight's largest extent: 1/20000 is a tenth of a pixel on a
// 2000-pixel view, so thinning never shows, and a 20-million-sample flight keeps a few
// thousand points.
PathData make_path_data(const Trajectory& trajectory, double tolerance_fraction = 5e-5);

struct AircraftMark {
  Vec3 position;
  double heading_deg = 0.0;  // clockwise from north
  double t_s = 0.0;
};
AircraftMark aircraft_at(const Trajectory& trajectory, double t_s);

enum PathPanel : unsigned {
  kTopPanel = 1u,
  kSideNorthPanel = 2u,  // altitude against north
  kSideEastPanel = 4u,   // altitude against east
  k3dPanel = 8u,
  kAllPanels = 15u,
};

struct PathViewInput {
  const PathData* data = nullptr;        // not owned; make_path_data(trajectory)
  std::optional<AircraftMark> aircraft;  // the replay position; the path ahead of it is dimmed
  unsigned panels = kAllPanels;
  double vertical_scale = 0.0;  // 3D altitude exaggeration; 0: automatic
  // The fixes of the recorded track the table was fitted to (gyropanel import), in the
  // flight's frame, drawn as dots under the path so that the fit can be judged by eye.
  const std::vector<Vec3>* recorded = nullptr;
};

struct PathViewState {
  OrbitCamera camera;
  std::optional<std::size_t> hover_point;  // index into data->points
  unsigned hover_panel = 0;
  bool orbiting = false;  // a drag that started in the 3D panel
};

struct Rect {
  ImVec2 min, max;
  bool contains(ImVec2 p) const { return p.x >= min.x && p.x < max.x && p.y >= min.y && p.y < max.y; }
};

// Top view and 3D side by side above the two side views (for the panels asked for).
struct PathViewLayout {
  std::optional<Rect> top, side_north, side_east, three_d;
};
PathViewLayout layout_path_view(ImVec2 min, ImVec2 max, unsigned panels);

// Plot specs of the 2D panels: distances in the data's units, ranges from the extents with a
// margin; the top view has equal scale on both axes.
PlotSpec top_view_spec(const PathData& data);
PlotSpec side_view_spec(const PathData& data, bool against_north);
// A world point on a 2D panel laid out from those specs.
ImVec2 top_view_point(const PlotLayout& layout, const PathData& data, const Vec3& p);
ImVec2 side_view_point(const PlotLayout& layout, const PathData& data, const Vec3& p, bool against_north);
double vertical_scale_of(const PathViewInput& in);

// Pure drawing of the whole view, or of one panel.
void draw_path_view(ImDrawList* dl, ImVec2 min, ImVec2 max, const PathViewInput& in, const PathViewState& state,
                    const ViewStyle& style = {});
void draw_top_view(ImDrawList* dl, const Rect& r, const PathViewInput& in, const PathViewState& state,
                   const ViewStyle& style);
void draw_side_view(ImDrawList* dl, const Rect& r, const PathViewInput& in, const PathViewState& state,
                    const ViewStyle& style, bool against_north);
void draw_3d_view(ImDrawList* dl, const Rect& r, const PathViewInput& in, const PathViewState& state,
                  const ViewStyle& style);

// The mouse: drag in the 3D panel orbits, the wheel zooms, a double-click resets the camera;
// on the 2D panels the point nearest the pointer is highlighted and a click asks to seek the
// replay to its time (returned, seconds).
std::optional<double> handle_path_input(const PathViewLayout& layout, const PointerInput& pointer,
                                        const PathViewInput& in, PathViewState& state, const ViewStyle& style = {});

std::optional<double> path_view_widget(const char* id, ImVec2 size_px, const PathViewInput& in, PathViewState& state,
                                       const ViewStyle& style = {});

}  // namespace gyropanel::views
