// Where a plot's data area goes and what its axes show.
#include <algorithm>
#include <cmath>

#include "gyropanel/views/plot.hpp"

namespace gyropanel::views {
namespace {

// How many ticks fit along an axis of length_px when each label needs label_px.
int tick_target(float length_px, float label_px) {
  return std::clamp(int(length_px / std::max(label_px, 1.0f)), 2, 10);
}

float widest_label(const TickSet& ts, const ViewStyle& style) {
  float w = 0.0f;
  for (const Tick& t : ts.major) w = std::max(w, measure_text(style, t.label).x);
  return w;
}

// Ticks whose labels do not collide along the axis: fewer ticks until they fit.
TickSet fitting_ticks(const AxisMap& map, float length_px, bool horizontal, const ViewStyle& style) {
  const float fp = font_px(style);
  int target = tick_target(length_px, horizontal ? 6.0f * fp : 2.5f * fp);
  TickSet ts = axis_ticks(map, target);
  for (int tries = 0; tries < 4 && ts.major.size() > 2; ++tries) {
    const float need = horizontal ? widest_label(ts, style) + fp : 1.6f * fp;
    const float have = length_px / float(std::max<std::size_t>(1, ts.major.size() - 1));
    if (have >= need || map.scale() == AxisScale::Log10) break;
    target = std::max(2, target / 2);
    ts = axis_ticks(map, target);
  }
  return ts;
}

// Widens the range of one axis so both have the same value per pixel.
void equalise(Range& rx, Range& ry, float w_px, float h_px) {
  const double ux = rx.span() / w_px, uy = ry.span() / h_px;  // units per pixel
  const double u = std::max(ux, uy);
  auto widen = [u](Range& r, float px) {
    const double c = 0.5 * (r.lo + r.hi), h = 0.5 * u * px;
    r = {c - h, c + h};
  };
  widen(rx, w_px);
  widen(ry, h_px);
}

}  // namespace

Range fitted_x_range(const PlotSpec& spec) {
  MinMax m;
  for (const PlotSeries& s : spec.series)
    if (s.data && !s.data->empty()) {
      m.add(s.data->x_range().lo);
      m.add(s.data->x_range().hi);
    }
  if (m.empty()) return spec.x.scale == AxisScale::Log10 ? Range{1.0, 10.0} : Range{0.0, 1.0};
  if (spec.x.scale == AxisScale::Log10) return padded_range(m.min, m.max, 0.02, AxisScale::Log10);
  if (m.min == m.max) return padded_range(m.min, m.max, 0.0);
  return {m.min, m.max};
}

Range fitted_y_range(const PlotSpec& spec, Range xr) {
  MinMax m;
  for (const PlotSeries& s : spec.series)
    if (s.data) m.merge(s.data->y_range_in(xr.lo, xr.hi));
  for (const ReferenceLine& r : spec.references) m.add(r.y);
  if (spec.y.include_zero) m.add(0.0);
  if (m.empty()) return spec.y.scale == AxisScale::Log10 ? Range{1.0, 10.0} : Range{0.0, 1.0};
  if (spec.y.scale == AxisScale::Log10) return padded_range(m.min, m.max, spec.y_pad_fraction, AxisScale::Log10);
  const Range padded = padded_range(m.min, m.max, m.min == m.max ? 0.0 : spec.y_pad_fraction);
  // Keep an exact zero at the edge: speed plots should start at 0, not below it.
  Range r = padded;
  if (m.min >= 0.0 && m.max > 0.0 && padded.lo < 0.0) r.lo = 0.0;
  if (m.max <= 0.0 && m.min < 0.0 && padded.hi > 0.0) r.hi = 0.0;
  return r;
}

PlotLayout layout_plot(const PlotSpec& spec, ImVec2 min, ImVec2 max, const ViewStyle& style) {
  PlotLayout l;
  l.frame_min = min;
  l.frame_max = max;
  const float fp = font_px(style);
  Range rx = spec.x.range ? *spec.x.range : fitted_x_range(spec);
  Range ry = spec.y.range ? *spec.y.range : fitted_y_range(spec, rx);

  // Margins: title and y-axis label above, tick labels and x-axis label below, y tick
  // labels on the left (measured, so long labels never overlap the area).
  const float top = std::round(fp * 1.8f);
  const float bottom = std::round(fp * 3.0f);
  const float right = std::round(fp * 1.5f);
  const float h_est = std::max(1.0f, (max.y - min.y) - top - bottom);
  const TickSet y_est = fitting_ticks(AxisMap(ry.lo, ry.hi, h_est, 0.0, spec.y.scale), h_est, false, style);
  const float left = std::max(spec.min_left_px, std::round(widest_label(y_est, style) + fp * 1.0f));

  l.area_min = ImVec2(std::round(min.x + left), std::round(min.y + top));
  l.area_max = ImVec2(std::round(max.x - right), std::round(max.y - bottom));
  l.area_max.x = std::max(l.area_max.x, l.area_min.x);
  l.area_max.y = std::max(l.area_max.y, l.area_min.y);
  const float w = l.area_max.x - l.area_min.x, h = l.area_max.y - l.area_min.y;
  if (spec.equal_aspect && w > 0 && h > 0 && spec.x.scale == AxisScale::Linear && spec.y.scale == AxisScale::Linear)
    equalise(rx, ry, w, h);

  l.x = AxisMap(rx.lo, rx.hi, l.area_min.x, l.area_max.x, spec.x.scale);
  l.y = AxisMap(ry.lo, ry.hi, l.area_max.y, l.area_min.y, spec.y.scale);  // up is +
  l.x_ticks = fitting_ticks(l.x, w, true, style);
  l.y_ticks = fitting_ticks(l.y, h, false, style);
  return l;
}

void align_left_margins(std::vector<PlotSpec>& specs, const std::vector<std::pair<ImVec2, ImVec2>>& rects,
                        const ViewStyle& style) {
  float left = 0.0f;
  for (std::size_t i = 0; i < specs.size() && i < rects.size(); ++i)
    left = std::max(left, layout_plot(specs[i], rects[i].first, rects[i].second, style).area_min.x - rects[i].first.x);
  for (PlotSpec& s : specs) s.min_left_px = left;
}

std::optional<double> plot_x_at(const PlotLayout& layout, ImVec2 p) {
  if (!layout.valid() || !layout.in_area(p)) return std::nullopt;
  return layout.x.to_value(p.x);
}

}  // namespace gyropanel::views
