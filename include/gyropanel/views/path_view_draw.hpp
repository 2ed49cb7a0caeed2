#pragma once
// Drawing helpers shared by the path view's panels (internal to the views library).
#include <optional>
#include <string>
#include <vector>

#include "gyropanel/views/marker_placer.hpp"
#include "gyropanel/views/path_view.hpp"

namespace gyropanel::views::detail {

// The 3D view's ground grid: the extents rounded out to whole steps of a nice spacing.
struct Grid {
  Range east, north;  // metres
  double step_m = 1.0;
};
Grid ground_grid(const Extents& e);

// Points [0, n) of the path are behind the aircraft (all of them without one).
std::size_t flown_count(const PathData& d, const std::optional<AircraftMark>& a);
void draw_screen_path(ImDrawList* dl, const std::vector<ImVec2>& pts, ImU32 col, float thickness);
// A maneuver's dot and number at p, each only where the placer finds room (false: no dot).
bool draw_marker(ImDrawList* dl, const ViewStyle& style, MarkerPlacer& placer, ImVec2 p, int maneuver);
// A filled arrowhead at p pointing along dir (screen), size pixels from centre to tip.
void draw_aircraft_arrow(ImDrawList* dl, ImVec2 p, ImVec2 dir, float size);
std::vector<std::string> point_readout(const PathData& d, std::size_t i);
void draw_readout_box(ImDrawList* dl, const ViewStyle& style, ImVec2 anchor, const Rect& bounds,
                      const std::vector<std::string>& lines);

}  // namespace gyropanel::views::detail
