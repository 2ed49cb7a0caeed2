#pragma once
// Speed over time per axis (the seed's Figure 11) and displacement over time per axis
// (Figure 12): the three axes in one plot with a legend, or one plot per axis, with the
// maneuver starts marked, a cursor at the replay time and a hover read-out.
#include <optional>
#include <vector>

#include <imgui.h>

#include "gyropanel/views/plot.hpp"
#include "gyropanel/views/pointer.hpp"
#include "gyropanel/views/trajectory_series.hpp"

namespace gyropanel::views {

enum class TimePlotKind { Speed, Displacement };
enum class TimePlotArrangement { Combined, Stacked };  // one plot, or x / y / z one above the other

struct TimePlotInput {
  const FlightSeries* series = nullptr;  // not owned; make_flight_series(trajectory)
  TimePlotKind kind = TimePlotKind::Speed;
  TimePlotArrangement arrangement = TimePlotArrangement::Combined;
  std::optional<double> replay_t_s;  // the cursor; nothing: no cursor
  bool maneuver_markers = true;
};

struct TimePlotState {
  std::optional<Range> visible_min;  // zoomed time range (minutes); nothing: whole flight
  std::optional<double> hover_min;   // time under the mouse (set by the handler)
};

// The plot specs the view draws (one, or three when stacked), and where each goes.
std::vector<PlotSpec> time_plot_specs(const TimePlotInput& in, const TimePlotState& state);
std::vector<PlotLayout> layout_time_plots(ImVec2 min, ImVec2 max, const TimePlotInput& in, const TimePlotState& state,
                                          const ViewStyle& style = {});

// Pure drawing into dl inside [min, max].
void draw_time_plot_view(ImDrawList* dl, ImVec2 min, ImVec2 max, const TimePlotInput& in, const TimePlotState& state,
                         const ViewStyle& style = {});
inline void draw_speed_view(ImDrawList* dl, ImVec2 min, ImVec2 max, TimePlotInput in, const TimePlotState& state,
                            const ViewStyle& style = {}) {
  in.kind = TimePlotKind::Speed;
  draw_time_plot_view(dl, min, max, in, state, style);
}
inline void draw_displacement_view(ImDrawList* dl, ImVec2 min, ImVec2 max, TimePlotInput in, const TimePlotState& state,
                                   const ViewStyle& style = {}) {
  in.kind = TimePlotKind::Displacement;
  draw_time_plot_view(dl, min, max, in, state, style);
}

// The mouse on the view: hover read-out, wheel zoom around the pointer, double-click resets
// the zoom; a click (or a drag with the button held) asks to seek the replay there.
// Returns the requested replay time in seconds.
std::optional<double> handle_time_plot_input(const std::vector<PlotLayout>& layouts, const PointerInput& in,
                                             const TimePlotInput& input, TimePlotState& state);

// The ImGui widget: an item of size_px at the cursor, drawn into the window's draw list.
std::optional<double> time_plot_widget(const char* id, ImVec2 size_px, const TimePlotInput& in, TimePlotState& state,
                                       const ViewStyle& style = {});

}  // namespace gyropanel::views
