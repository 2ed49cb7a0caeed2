#pragma once
// The one small plotting component behind every analysis view (Debian has no ImPlot): axes
// with 1-2-5 or decade ticks and unit labels, several decimated series, horizontal reference
// lines, maneuver markers, a cursor, a legend and a hover read-out, drawn into an ImDrawList.
// Layout and drawing are pure functions of their inputs; the views' *_widget functions add the
// mouse (pointer.hpp).
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <imgui.h>

#include "gyropanel/views/axis.hpp"
#include "gyropanel/views/series.hpp"
#include "gyropanel/views/view_style.hpp"

namespace gyropanel::views {

struct AxisSpec {
  std::string name;  // "time", "speed"
  std::string unit;  // "min", "km/h"; shown as "time (min)"
  AxisScale scale = AxisScale::Linear;
  std::optional<Range> range;  // nullopt: fitted to the data
  bool include_zero = false;   // a fitted y axis always shows 0
  int readout_decimals = -1;   // hover read-out decimals; -1: one more than the ticks

  std::string label() const { return unit.empty() ? name : name + " (" + unit + ")"; }
  static AxisSpec of(std::string name, std::string unit, AxisScale scale = AxisScale::Linear) {
    AxisSpec a;
    a.name = std::move(name);
    a.unit = std::move(unit);
    a.scale = scale;
    return a;
  }
};

struct PlotSeries {
  std::string name;                     // legend and read-out
  const SampledSeries* data = nullptr;  // not owned; must outlive the draw call
  ImU32 colour = colour::kPath;
};

struct ReferenceLine {  // horizontal, e.g. the exact value
  double y = 0.0;
  std::string label;  // legend entry (empty: none)
  ImU32 colour = colour::kReference;
};

struct XMarker {  // a faint vertical line with a short label at the top
  double x = 0.0;
  std::string label;
};

struct PlotSpec {
  std::string title;
  AxisSpec x, y;
  std::vector<PlotSeries> series;
  std::vector<ReferenceLine> references;
  std::vector<XMarker> markers;
  std::optional<double> cursor_x;  // the replay time, in x units
  bool legend = true;
  bool equal_aspect = false;     // same units per pixel on both axes (maps)
  double y_pad_fraction = 0.05;  // fitted y axes: room above and below the data
  float min_left_px = 0.0f;      // at least this much room for the y labels
};

struct PlotLayout {
  ImVec2 frame_min, frame_max;  // everything the plot draws stays inside
  ImVec2 area_min, area_max;    // the data area, in whole pixels
  AxisMap x, y;                 // value <-> pixel inside the area
  TickSet x_ticks, y_ticks;

  bool valid() const { return area_max.x - area_min.x >= 4.0f && area_max.y - area_min.y >= 4.0f; }
  bool in_area(ImVec2 p) const {
    return p.x >= area_min.x && p.x <= area_max.x && p.y >= area_min.y && p.y <= area_max.y;
  }
  ImVec2 to_screen(double x_value, double y_value) const { return ImVec2(x.px(x_value), y.px(y_value)); }
  int columns() const { return int(area_max.x - area_min.x); }
};

// The x range the data covers (the union of the series; padded by a factor on log axes).
Range fitted_x_range(const PlotSpec& spec);
// The y range of the data inside x_range (O(log N) per series), the references and 0 when
// asked, padded and rounded to ticks.
Range fitted_y_range(const PlotSpec& spec, Range x_range);

PlotLayout layout_plot(const PlotSpec& spec, ImVec2 min, ImVec2 max, const ViewStyle& style);
// Plots stacked one above the other get the same left margin, so their x axes line up.
void align_left_margins(std::vector<PlotSpec>& specs, const std::vector<std::pair<ImVec2, ImVec2>>& rects,
                        const ViewStyle& style);

// The pieces, for views that draw their own data between the frame and the overlays.
void draw_plot_frame(ImDrawList* dl, const PlotLayout& layout, const PlotSpec& spec, const ViewStyle& style);
void draw_plot_series(ImDrawList* dl, const PlotLayout& layout, const PlotSpec& spec, const ViewStyle& style);
void draw_plot_overlays(ImDrawList* dl, const PlotLayout& layout, const PlotSpec& spec, const ViewStyle& style);

// The x markers that are drawn, and which of them with their label. Markers come in x order
// (maneuvers in time order); however many there are they stay legible: a line closer than
// kMarkerGapPx to the last one drawn is left out, and so is a label that would run into
// the last label drawn.
inline constexpr float kMarkerGapPx = 6.0f;
struct PlacedMarker {
  std::size_t index = 0;  // into spec.markers
  float x_px = 0.0f;
  bool labelled = false;
};
std::vector<PlacedMarker> place_x_markers(const PlotLayout& layout, const PlotSpec& spec, const ViewStyle& style);

// The legend: the named series, then the labelled reference lines, in a box in the area's
// top-right corner (no entries, no box). The hover read-out keeps clear of it.
struct Legend {
  struct Entry {
    const std::string* text;
    ImU32 col;
    bool dashed;  // a reference line
  };
  struct Box {
    ImVec2 min, max;
  };
  std::vector<Entry> entries;
  Box box;
};
Legend layout_legend(const PlotLayout& layout, const PlotSpec& spec, const ViewStyle& style);

// One series drawn into the area: raw samples when there are few per pixel, otherwise a
// min/max bar per pixel column joined by the columns' first and last values.
void draw_series(ImDrawList* dl, const PlotLayout& layout, const SampledSeries& s, ImU32 col, float thickness);

// The sample of every series nearest to x (in x units), for the hover read-out.
struct HoverSample {
  std::size_t series = 0;
  std::size_t index = 0;
  double x = 0.0, y = 0.0;
};
std::vector<HoverSample> hover_samples(const PlotSpec& spec, double x);
void draw_hover(ImDrawList* dl, const PlotLayout& layout, const PlotSpec& spec, const ViewStyle& style, double x);
// Where the read-out box of that size goes for the hover line at screen x = px: beside the
// line, inside the area, no higher than top, and clear of the legend.
ImVec2 hover_box_corner(const PlotLayout& layout, const Legend& legend, float px, ImVec2 size, float top);

// The x value under a screen point, or nothing outside the data area.
std::optional<double> plot_x_at(const PlotLayout& layout, ImVec2 p);

// Frame, series, overlays and (when hover_x is set) the read-out.
PlotLayout draw_plot(ImDrawList* dl, ImVec2 min, ImVec2 max, const PlotSpec& spec, const ViewStyle& style,
                     std::optional<double> hover_x = std::nullopt);

}  // namespace gyropanel::views
