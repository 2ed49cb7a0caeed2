#include "gyropanel/views/time_plots_view.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "gyropanel/model/units.hpp"

namespace gyropanel::views {
namespace {

struct AxisSeries {
  const char* name;
  const char* short_name;
  const SampledSeries* data;
  ImU32 colour;
};

std::vector<AxisSeries> axes_of(const TimePlotInput& in) {
  const FlightSeries& f = *in.series;
  if (in.kind == TimePlotKind::Speed)
    return {{"v_x (north)", "v_x", &f.v_north_kmh, colour::kNorth},
            {"v_y (east)", "v_y", &f.v_east_kmh, colour::kEast},
            {"v_z (up)", "v_z", &f.v_up_kmh, colour::kUp}};
  return {{"x (north)", "x", &f.x_north, colour::kNorth},
          {"y (east)", "y", &f.y_east, colour::kEast},
          {"z (up)", "z", &f.z_up, colour::kUp}};
}

PlotSpec base_spec(const TimePlotInput& in, const TimePlotState& state) {
  const FlightSeries& f = *in.series;
  PlotSpec spec;
  spec.x = AxisSpec::of("t", "min");
  spec.x.range = state.visible_min ? *state.visible_min : Range{0.0, std::max(f.duration_min, 1e-9)};
  spec.x.readout_decimals = 2;
  if (in.kind == TimePlotKind::Speed) {
    spec.y = AxisSpec::of("speed", "km/h");
    spec.y.include_zero = true;
  } else {
    spec.y = AxisSpec::of("displacement", unit_symbol(f.distance_unit));
  }
  if (in.replay_t_s) spec.cursor_x = *in.replay_t_s / units::kSecondsPerMinute;
  if (in.maneuver_markers)
    for (std::size_t m = 0; m < f.maneuver_start_min.size(); ++m)
      spec.markers.push_back({f.maneuver_start_min[m], std::to_string(m + 1)});
  return spec;
}

std::vector<std::pair<ImVec2, ImVec2>> time_plot_rects(ImVec2 min, ImVec2 max, std::size_t count) {
  std::vector<std::pair<ImVec2, ImVec2>> r;
  const float h = (max.y - min.y) / float(std::max<std::size_t>(count, 1));
  for (std::size_t i = 0; i < count; ++i)
    r.push_back({ImVec2(min.x, std::round(min.y + h * float(i))), ImVec2(max.x, std::round(min.y + h * float(i + 1)))});
  return r;
}

}  // namespace

std::vector<PlotSpec> time_plot_specs(const TimePlotInput& in, const TimePlotState& state) {
  std::vector<PlotSpec> specs;
  if (!in.series) return specs;
  const std::string what = in.kind == TimePlotKind::Speed ? "Speed per axis" : "Displacement per axis";
  std::string flight;  // appended, not "literal" + string: GCC 12 warns falsely on that
  if (!in.series->flight_name.empty()) flight.append(" - ").append(in.series->flight_name);
  const auto axes = axes_of(in);
  if (in.arrangement == TimePlotArrangement::Combined) {
    PlotSpec spec = base_spec(in, state);
    spec.title = what + flight;
    for (const AxisSeries& a : axes) spec.series.push_back({a.name, a.data, a.colour});
    specs.push_back(std::move(spec));
    return specs;
  }
  for (const AxisSeries& a : axes) {
    PlotSpec spec = base_spec(in, state);
    spec.title = std::string(a.name) + flight;
    spec.y.name = a.short_name;
    spec.legend = false;
    spec.series.push_back({a.name, a.data, a.colour});
    specs.push_back(std::move(spec));
  }
  return specs;
}

std::vector<PlotLayout> layout_time_plots(ImVec2 min, ImVec2 max, const TimePlotInput& in, const TimePlotState& state,
                                          const ViewStyle& style) {
  auto specs = time_plot_specs(in, state);
  const auto rects = time_plot_rects(min, max, specs.size());
  align_left_margins(specs, rects, style);
  std::vector<PlotLayout> layouts;
  for (std::size_t i = 0; i < specs.size(); ++i)
    layouts.push_back(layout_plot(specs[i], rects[i].first, rects[i].second, style));
  return layouts;
}

void draw_time_plot_view(ImDrawList* dl, ImVec2 min, ImVec2 max, const TimePlotInput& in, const TimePlotState& state,
                         const ViewStyle& style) {
  dl->AddRectFilled(min, max, colour::kBackground);
  if (!in.series) {
    draw_text(dl, style, ImVec2(0.5f * (min.x + max.x), 0.5f * (min.y + max.y)), colour::kTextDim, "no flight", 0.5f,
              0.5f);
    return;
  }
  auto specs = time_plot_specs(in, state);
  const auto rects = time_plot_rects(min, max, specs.size());
  align_left_margins(specs, rects, style);
  for (std::size_t i = 0; i < specs.size(); ++i)
    draw_plot(dl, rects[i].first, rects[i].second, specs[i], style, state.hover_min);
}

std::optional<double> handle_time_plot_input(const std::vector<PlotLayout>& layouts, const PointerInput& in,
                                             const TimePlotInput& input, TimePlotState& state) {
  state.hover_min.reset();
  if (!input.series || (!in.hovered && !in.down)) return std::nullopt;
  const double duration = std::max(input.series->duration_min, 1e-9);
  std::optional<double> x;
  const PlotLayout* under = nullptr;
  for (const PlotLayout& l : layouts)
    if (auto v = plot_x_at(l, in.pos)) {
      x = v;
      under = &l;
    }
  // While scrubbing, the pointer may leave the area sideways: clamp to its edges.
  if (!x && in.down && !layouts.empty()) {
    const PlotLayout& l = layouts.front();
    x = l.x.to_value(std::clamp(in.pos.x, l.area_min.x, l.area_max.x));
    under = &l;
  }
  if (!x) return std::nullopt;
  if (in.hovered) state.hover_min = *x;

  if (in.double_clicked) {
    state.visible_min.reset();
  } else if (in.wheel != 0.0f && under) {
    // Zoom about the pointer: the time under it stays under it.
    const Range r = state.visible_min ? *state.visible_min : Range{0.0, duration};
    const double f = std::pow(0.8, double(in.wheel));
    const double span = std::clamp(r.span() * f, duration * 1e-6, duration);
    const double frac = (*x - r.lo) / r.span();
    double lo = *x - frac * span;
    lo = std::clamp(lo, 0.0, duration - span);
    state.visible_min = Range{lo, lo + span};
    if (span >= duration) state.visible_min.reset();
  }
  if (in.clicked || in.down) return std::clamp(*x, 0.0, duration) * units::kSecondsPerMinute;
  return std::nullopt;
}

std::optional<double> time_plot_widget(const char* id, ImVec2 size_px, const TimePlotInput& in, TimePlotState& state,
                                       const ViewStyle& style) {
  ImVec2 min, max;
  const PointerInput pointer = pointer_item(id, size_px, min, max);
  const auto layouts = layout_time_plots(min, max, in, state, style);
  const auto seek = handle_time_plot_input(layouts, pointer, in, state);
  draw_time_plot_view(ImGui::GetWindowDrawList(), min, max, in, state, style);
  return seek;
}

}  // namespace gyropanel::views
