// The path view's data and geometry: thinned polyline, markers, panel layout, 2D mappings.
#include <algorithm>
#include <cmath>

#include "gyropanel/views/path_view.hpp"
#include "gyropanel/views/path_view_draw.hpp"

namespace gyropanel::views {
namespace {

double largest_span_m(const Extents& e) {
  return std::max({e.x_max_m - e.x_min_m, e.y_max_m - e.y_min_m, e.z_max_m - e.z_min_m});
}

// Extents padded by a fraction of the largest horizontal span on every side, so the path
// never touches the frame; a flight that never moves still gets a 100 m square.
Range padded(double lo, double hi, double span_m) {
  const double pad = std::max(span_m * 0.06, 50.0);
  return {lo - pad, hi + pad};
}

}  // namespace

detail::Grid detail::ground_grid(const Extents& e) {
  const double span = std::max({e.x_max_m - e.x_min_m, e.y_max_m - e.y_min_m, 100.0});
  const double step = nice_step(span, 6);
  auto outward = [step](double lo, double hi) {
    return Range{std::floor(lo / step) * step, std::ceil(hi / step) * step};
  };
  return {outward(e.y_min_m, e.y_max_m), outward(e.x_min_m, e.x_max_m), step};
}

PathData make_path_data(const Trajectory& trajectory, double tolerance_fraction) {
  PathData d;
  d.flight_name = flight_title(trajectory.plan());
  d.extents = trajectory.summary().extents;
  d.duration_s = trajectory.duration_s();
  if (!trajectory.plan().settings.environment.wind.empty()) d.wind = trajectory.state_at(0.0).wind;
  const auto& samples = trajectory.samples();
  d.source_samples = samples.size();
  const Extents& e = d.extents;
  Extents horizontal = e;
  horizontal.z_min_m = horizontal.z_max_m = 0.0;
  Extents vertical{};
  vertical.z_min_m = e.z_min_m;
  vertical.z_max_m = e.z_max_m;
  d.horizontal_unit = pick_distance_unit(horizontal);
  d.altitude_unit = pick_distance_unit(vertical);

  // Thinning: keep a sample once it is tolerance away from the last kept one, so every
  // dropped sample lies within tolerance of a kept neighbour. Maneuver starts are kept.
  d.tolerance_m = std::max(largest_span_m(e), 1.0) * tolerance_fraction;
  const int n_p = std::max(1, trajectory.options().steps_per_maneuver);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const bool boundary = i % std::size_t(n_p) == 0 || i + 1 == samples.size();
    if (boundary || d.points.empty() || distance_m(samples[i].position, d.points.back()) >= d.tolerance_m) {
      d.points.push_back(samples[i].position);
      d.t_s.push_back(samples[i].t_s);
    }
  }
  for (int m = 1; m <= trajectory.plan().maneuver_count(); ++m) {
    const double t = trajectory.start_time_s(m);
    d.markers.push_back({m, t, trajectory.state_at(t).position});
  }
  return d;
}

AircraftMark aircraft_at(const Trajectory& trajectory, double t_s) {
  const FlightState s = trajectory.state_at(t_s);
  return {s.position, s.heading_deg, s.t_s};
}

PathViewLayout layout_path_view(ImVec2 min, ImVec2 max, unsigned panels) {
  PathViewLayout l;
  const bool top = panels & kTopPanel, three = panels & k3dPanel;
  const bool sn = panels & kSideNorthPanel, se = panels & kSideEastPanel;
  const float h = max.y - min.y;
  // Upper row: the maps; lower row (a third of the height): the side views.
  const bool upper = top || three, lower = sn || se;
  const float split = (upper && lower) ? std::round(min.y + h * 0.68f) : (upper ? max.y : min.y);
  auto row = [](float x0, float x1, float y0, float y1, bool a, bool b, std::optional<Rect>& ra,
                std::optional<Rect>& rb) {
    const float mid = (a && b) ? std::round(0.5f * (x0 + x1)) : (a ? x1 : x0);
    if (a) ra = Rect{ImVec2(x0, y0), ImVec2(mid, y1)};
    if (b) rb = Rect{ImVec2(mid, y0), ImVec2(x1, y1)};
  };
  if (upper) row(min.x, max.x, min.y, split, top, three, l.top, l.three_d);
  if (lower) row(min.x, max.x, split, max.y, sn, se, l.side_north, l.side_east);
  return l;
}

PlotSpec top_view_spec(const PathData& d) {
  const double per = metres_per(d.horizontal_unit);
  const Extents& e = d.extents;
  const double span = std::max(e.x_max_m - e.x_min_m, e.y_max_m - e.y_min_m);
  const Range east = padded(e.y_min_m, e.y_max_m, span), north = padded(e.x_min_m, e.x_max_m, span);
  PlotSpec spec;
  spec.title = "Top view, north up";
  if (!d.flight_name.empty()) spec.title.append(" - ").append(d.flight_name);
  spec.x = AxisSpec::of("east", unit_symbol(d.horizontal_unit));
  spec.y = AxisSpec::of("north", unit_symbol(d.horizontal_unit));
  spec.x.range = Range{east.lo / per, east.hi / per};
  spec.y.range = Range{north.lo / per, north.hi / per};
  spec.equal_aspect = true;
  spec.legend = false;
  return spec;
}

PlotSpec side_view_spec(const PathData& d, bool against_north) {
  const double per_h = metres_per(d.horizontal_unit), per_a = metres_per(d.altitude_unit);
  const Extents& e = d.extents;
  const double span = std::max(e.x_max_m - e.x_min_m, e.y_max_m - e.y_min_m);
  const Range h = against_north ? padded(e.x_min_m, e.x_max_m, span) : padded(e.y_min_m, e.y_max_m, span);
  const double z_lo = std::min(0.0, e.z_min_m), z_hi = std::max(0.0, e.z_max_m);
  const double z_pad = std::max((z_hi - z_lo) * 0.08, 10.0);
  PlotSpec spec;
  spec.title = against_north ? "Altitude against north" : "Altitude against east";
  spec.x = AxisSpec::of(against_north ? "north" : "east", unit_symbol(d.horizontal_unit));
  spec.y = AxisSpec::of("altitude", unit_symbol(d.altitude_unit));
  spec.x.range = Range{h.lo / per_h, h.hi / per_h};
  spec.y.range = Range{(z_lo - (z_lo < 0.0 ? z_pad : 0.0)) / per_a, (z_hi + z_pad) / per_a};
  spec.legend = false;
  return spec;
}

ImVec2 top_view_point(const PlotLayout& l, const PathData& d, const Vec3& p) {
  const double per = metres_per(d.horizontal_unit);
  return l.to_screen(p.y / per, p.x / per);  // east right, north up
}

ImVec2 side_view_point(const PlotLayout& l, const PathData& d, const Vec3& p, bool against_north) {
  const double per_h = metres_per(d.horizontal_unit), per_a = metres_per(d.altitude_unit);
  return l.to_screen((against_north ? p.x : p.y) / per_h, p.z / per_a);
}

double vertical_scale_of(const PathViewInput& in) {
  if (in.vertical_scale > 0.0) return in.vertical_scale;
  return in.data ? auto_vertical_scale(in.data->extents) : 1.0;
}

}  // namespace gyropanel::views
