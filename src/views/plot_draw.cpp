// Drawing a laid-out plot: frame and axes, decimated series, overlays, hover read-out.
#include <algorithm>
#include <cmath>

#include "gyropanel/views/plot.hpp"

namespace gyropanel::views {
namespace {

// Far-off values still draw as lines leaving the area, without float overflow.
float clamp_px(double v) { return float(std::clamp(v, -1e5, 1e5)); }

int decimals_for(double step) { return step > 0.0 ? std::max(0, int(-std::floor(std::log10(step) + 1e-9))) : 0; }

int readout_decimals(const AxisSpec& axis, const TickSet& ticks) {
  if (axis.readout_decimals >= 0) return axis.readout_decimals;
  return std::min(6, decimals_for(ticks.step) + (ticks.step > 0.0 ? 1 : 0));
}

std::string with_unit(const std::string& value, const std::string& unit) {
  return unit.empty() ? value : value + " " + unit;
}

void vertical_dotted(ImDrawList* dl, float x, float y0, float y1, ImU32 col) {
  for (float y = y0; y < y1; y += 4.0f) dl->AddLine(ImVec2(x, y), ImVec2(x, std::min(y + 2.0f, y1)), col, 1.0f);
}

}  // namespace

void draw_plot_frame(ImDrawList* dl, const PlotLayout& l, const PlotSpec& spec, const ViewStyle& style) {
  dl->AddRectFilled(l.frame_min, l.frame_max, colour::kBackground);
  if (!l.valid()) return;
  const float fp = font_px(style);
  dl->AddRectFilled(l.area_min, l.area_max, colour::kPlotArea);

  // Grid: minor, then major, then the zero line, all inside the area. Lines sit on whole
  // pixels: AddLine adds the half pixel that makes a 1-pixel line crisp.
  for (double v : l.x_ticks.minor) {
    const float x = std::round(l.x.px(v));
    if (x > l.area_min.x && x < l.area_max.x)
      dl->AddLine(ImVec2(x, l.area_min.y), ImVec2(x, l.area_max.y), colour::kGridMinor);
  }
  for (double v : l.y_ticks.minor) {
    const float y = std::round(l.y.px(v));
    if (y > l.area_min.y && y < l.area_max.y)
      dl->AddLine(ImVec2(l.area_min.x, y), ImVec2(l.area_max.x, y), colour::kGridMinor);
  }
  for (const Tick& t : l.x_ticks.major) {
    const float x = std::round(l.x.px(t.value));
    if (x < l.area_min.x - 0.5f || x > l.area_max.x + 0.5f) continue;
    dl->AddLine(ImVec2(x, l.area_min.y), ImVec2(x, l.area_max.y), colour::kGrid);
    dl->AddLine(ImVec2(x, l.area_max.y), ImVec2(x, l.area_max.y + 4.0f), colour::kFrame);
    draw_text(dl, style, ImVec2(x, l.area_max.y + 5.0f), colour::kText, t.label, 0.5f, 0.0f);
  }
  for (const Tick& t : l.y_ticks.major) {
    const float y = std::round(l.y.px(t.value));
    if (y < l.area_min.y - 0.5f || y > l.area_max.y + 0.5f) continue;
    dl->AddLine(ImVec2(l.area_min.x, y), ImVec2(l.area_max.x, y), colour::kGrid);
    dl->AddLine(ImVec2(l.area_min.x - 4.0f, y), ImVec2(l.area_min.x, y), colour::kFrame);
    draw_text(dl, style, ImVec2(l.area_min.x - 6.0f, y), colour::kText, t.label, 1.0f, 0.5f);
  }
  if (spec.y.scale == AxisScale::Linear && l.y.v0() < 0.0 && l.y.v1() > 0.0) {
    const float y = std::round(l.y.px(0.0));
    dl->AddLine(ImVec2(l.area_min.x, y), ImVec2(l.area_max.x, y), colour::kFrame);
  }
  dl->AddRect(l.area_min, l.area_max, colour::kFrame);

  // Axis labels (with units) and the title.
  draw_text(dl, style, ImVec2(0.5f * (l.area_min.x + l.area_max.x), l.area_max.y + 5.0f + 1.3f * fp), colour::kTextDim,
            spec.x.label(), 0.5f, 0.0f);
  const std::string ylabel = spec.y.label();
  draw_text(dl, style, ImVec2(l.frame_min.x + 4.0f, l.area_min.y - 4.0f), colour::kTextDim, ylabel, 0.0f, 1.0f);
  if (!spec.title.empty()) {
    const float yw = measure_text(style, ylabel).x, room_left = l.frame_min.x + yw + fp;
    // Centred unless it would run into the y-axis label; then right-aligned. Too long, it
    // first loses its " - flight name" part (the window's title and the tab name the flight),
    // and only then is cut short ("...").
    const float room = l.area_max.x - room_left;
    std::string_view wanted = spec.title;
    if (const std::size_t dash = wanted.find(" - ");
        dash != std::string_view::npos && measure_text(style, wanted).x > room)
      wanted = wanted.substr(0, dash);
    const std::string title = fit_text(style, wanted, room);
    const float tw = measure_text(style, title).x, cx = 0.5f * (l.area_min.x + l.area_max.x);
    const bool centred = cx - 0.5f * tw > room_left;
    draw_text(dl, style, ImVec2(centred ? cx : l.area_max.x, l.area_min.y - 4.0f), colour::kText, title,
              centred ? 0.5f : 1.0f, 1.0f);
  }
}

void draw_series(ImDrawList* dl, const PlotLayout& l, const SampledSeries& s, ImU32 col, float thickness) {
  if (s.empty() || !l.valid()) return;
  const auto xs = s.x();
  const auto ys = s.y();
  const double xlo = std::min(l.x.v0(), l.x.v1()), xhi = std::max(l.x.v0(), l.x.v1());
  const std::size_t i0 = s.lower_index(xlo), i1 = s.upper_index(xhi);
  // One sample beyond each edge keeps the line running out of the area.
  const std::size_t a = i0 > 0 ? i0 - 1 : 0, b = std::min(s.size(), i1 + 1);
  const int w = l.columns();
  thread_local std::vector<ImVec2> pts;
  pts.clear();
  auto to_px = [&](double x, double y) { return ImVec2(clamp_px(l.x.to_px(x)), clamp_px(l.y.to_px(y))); };
  auto flush = [&] {
    if (pts.size() >= 2) draw_polyline(dl, pts.data(), int(pts.size()), col, thickness);
    pts.clear();
  };

  if (i1 - std::min(i0, i1) <= std::size_t(2 * w)) {
    // Few samples per pixel: the samples themselves; NaN breaks the line.
    for (std::size_t i = a; i < b; ++i) {
      if (std::isfinite(ys[i]))
        pts.push_back(to_px(xs[i], ys[i]));
      else
        flush();
    }
    flush();
    return;
  }

  thread_local std::vector<double> bounds;
  thread_local std::vector<Column> cols;
  bounds = column_bounds(l.x, l.area_min.x, w);
  decimate(s, bounds, cols);
  if (a < i0 && std::isfinite(ys[a])) pts.push_back(to_px(xs[a], ys[a]));
  const float half = std::max(0.5f, 0.5f * thickness);
  for (std::size_t c = 0; c < cols.size(); ++c) {
    const Column& k = cols[c];
    if (k.empty() || k.range.empty()) continue;
    const float xc = l.area_min.x + float(c) + 0.5f;
    if (std::isfinite(k.first)) pts.emplace_back(xc, clamp_px(l.y.to_px(k.first)));
    if (std::isfinite(k.last) && k.last != k.first) pts.emplace_back(xc, clamp_px(l.y.to_px(k.last)));
    // Every extreme in the column is covered by its min/max bar.
    const float y_top = clamp_px(l.y.to_px(k.range.max)), y_bot = clamp_px(l.y.to_px(k.range.min));
    if (std::fabs(y_bot - y_top) > 1.0f)
      dl->AddRectFilled(ImVec2(xc - half, std::min(y_top, y_bot)), ImVec2(xc + half, std::max(y_top, y_bot)), col);
  }
  if (b > i1 && std::isfinite(ys[i1])) pts.push_back(to_px(xs[i1], ys[i1]));
  flush();
}

void draw_plot_series(ImDrawList* dl, const PlotLayout& l, const PlotSpec& spec, const ViewStyle& style) {
  if (!l.valid()) return;
  dl->PushClipRect(l.area_min, l.area_max, true);
  for (const PlotSeries& s : spec.series)
    if (s.data) draw_series(dl, l, *s.data, s.colour, style.line_px);
  dl->PopClipRect();
}

std::vector<PlacedMarker> place_x_markers(const PlotLayout& l, const PlotSpec& spec, const ViewStyle& style) {
  std::vector<PlacedMarker> out;
  float last_line = -1e30f, label_free_from = -1e30f;
  for (std::size_t i = 0; i < spec.markers.size(); ++i) {
    const XMarker& m = spec.markers[i];
    const float x = std::round(l.x.px(m.x));
    if (x < l.area_min.x || x > l.area_max.x || std::fabs(x - last_line) < kMarkerGapPx) continue;
    last_line = x;
    const bool labelled = x + 3.0f >= label_free_from;
    if (labelled) label_free_from = x + 3.0f + measure_text(style, m.label).x + 4.0f;
    out.push_back({i, x, labelled});
  }
  return out;
}

Legend layout_legend(const PlotLayout& l, const PlotSpec& spec, const ViewStyle& style) {
  Legend legend;
  if (spec.legend) {
    for (const PlotSeries& s : spec.series)
      if (!s.name.empty()) legend.entries.push_back({&s.name, s.colour, false});
    for (const ReferenceLine& r : spec.references)
      if (!r.label.empty()) legend.entries.push_back({&r.label, r.colour, true});
  }
  if (legend.entries.empty()) return legend;
  const float fp = font_px(style);
  float tw = 0.0f;
  for (const Legend::Entry& e : legend.entries) tw = std::max(tw, measure_text(style, *e.text).x);
  const float row = std::round(fp * 1.3f), swatch = std::round(fp * 1.6f), pad = 5.0f;
  legend.box.max = ImVec2(l.area_max.x - 6.0f, l.area_min.y + 6.0f + 2 * pad + row * float(legend.entries.size()));
  legend.box.min = ImVec2(legend.box.max.x - (tw + swatch + 3 * pad), l.area_min.y + 6.0f);
  return legend;
}

void draw_plot_overlays(ImDrawList* dl, const PlotLayout& l, const PlotSpec& spec, const ViewStyle& style) {
  if (!l.valid()) return;
  const float fp = font_px(style);
  dl->PushClipRect(l.area_min, l.area_max, true);
  for (const PlacedMarker& p : place_x_markers(l, spec, style)) {
    vertical_dotted(dl, p.x_px, l.area_min.y, l.area_max.y, with_alpha(colour::kMarker, 110));
    if (p.labelled)
      draw_text(dl, style, ImVec2(p.x_px + 3.0f, l.area_min.y + 2.0f), colour::kMarker, spec.markers[p.index].label);
  }
  for (const ReferenceLine& r : spec.references) {
    const float y = std::round(l.y.px(r.y));
    draw_dashed_line(dl, ImVec2(l.area_min.x, y), ImVec2(l.area_max.x, y), r.colour, 1.5f);
  }
  if (spec.cursor_x) {
    const float x = std::round(l.x.px(*spec.cursor_x));
    if (x >= l.area_min.x && x <= l.area_max.x) {
      dl->AddLine(ImVec2(x, l.area_min.y), ImVec2(x, l.area_max.y), colour::kCursor, 2.0f);
      dl->AddTriangleFilled(ImVec2(x - 5.0f, l.area_min.y), ImVec2(x + 5.0f, l.area_min.y),
                            ImVec2(x, l.area_min.y + 7.0f), colour::kCursor);
    }
  }

  const Legend legend = layout_legend(l, spec, style);
  if (!legend.entries.empty()) {
    const float row = std::round(fp * 1.3f), swatch = std::round(fp * 1.6f), pad = 5.0f;
    dl->AddRectFilled(legend.box.min, legend.box.max, colour::kTooltip);
    dl->AddRect(legend.box.min, legend.box.max, colour::kGrid);
    for (std::size_t i = 0; i < legend.entries.size(); ++i) {
      const Legend::Entry& e = legend.entries[i];
      const float y = legend.box.min.y + pad + row * (float(i) + 0.5f);
      const ImVec2 a(legend.box.min.x + pad, y), b(legend.box.min.x + pad + swatch, y);
      if (e.dashed)
        draw_dashed_line(dl, a, b, e.col, 1.5f, 4.0f, 3.0f);
      else
        dl->AddLine(a, b, e.col, 2.0f);
      draw_text(dl, style, ImVec2(b.x + pad, y), colour::kText, *e.text, 0.0f, 0.5f);
    }
  }
  dl->PopClipRect();
}

std::vector<HoverSample> hover_samples(const PlotSpec& spec, double x) {
  std::vector<HoverSample> out;
  for (std::size_t k = 0; k < spec.series.size(); ++k) {
    const SampledSeries* s = spec.series[k].data;
    if (!s) continue;
    if (auto i = s->nearest_index(x)) out.push_back({k, *i, s->x()[*i], s->y()[*i]});
  }
  return out;
}

ImVec2 hover_box_corner(const PlotLayout& l, const Legend& legend, float px, ImVec2 size, float top) {
  // Right of the line, or left of it when that would leave the area.
  float bx = px + 10.0f;
  if (bx + size.x > l.area_max.x) bx = px - 10.0f - size.x;
  bx = std::max(bx, l.frame_min.x);
  // At the top, or under the legend when it would cover it.
  float by = top;
  if (!legend.entries.empty() && bx < legend.box.max.x && bx + size.x > legend.box.min.x) by = legend.box.max.y + 4.0f;
  return ImVec2(bx, by);
}

void draw_hover(ImDrawList* dl, const PlotLayout& l, const PlotSpec& spec, const ViewStyle& style, double x) {
  if (!l.valid()) return;
  const float fp = font_px(style);
  const float px = std::round(l.x.px(x));
  if (px < l.area_min.x || px > l.area_max.x) return;
  dl->PushClipRect(l.frame_min, l.frame_max, true);
  dl->AddLine(ImVec2(px, l.area_min.y), ImVec2(px, l.area_max.y), colour::kHover, 1.0f);

  const auto samples = hover_samples(spec, x);
  std::vector<std::pair<std::string, ImU32>> lines;
  lines.emplace_back(spec.x.name + " = " + with_unit(fixed_text(x, readout_decimals(spec.x, l.x_ticks)), spec.x.unit),
                     colour::kText);
  const int yd = readout_decimals(spec.y, l.y_ticks);
  for (const HoverSample& h : samples) {
    const PlotSeries& s = spec.series[h.series];
    const ImVec2 p = l.to_screen(h.x, h.y);
    if (l.in_area(p)) dl->AddCircleFilled(p, 3.5f, s.colour);
    lines.emplace_back(s.name + ": " + with_unit(fixed_text(h.y, yd), spec.y.unit), s.colour);
  }
  float tw = 0.0f;
  for (const auto& [text, col] : lines) tw = std::max(tw, measure_text(style, text).x);
  const float row = std::round(fp * 1.3f), pad = 5.0f;
  const ImVec2 size(tw + 2 * pad, row * float(lines.size()) + 2 * pad);
  // Under the row of maneuver numbers, which it would hide.
  const float top = l.area_min.y + 4.0f + (spec.markers.empty() ? 0.0f : row);
  const ImVec2 bmin = hover_box_corner(l, layout_legend(l, spec, style), px, size, top);
  const ImVec2 bmax(bmin.x + size.x, bmin.y + size.y);
  dl->AddRectFilled(bmin, bmax, colour::kTooltip);
  dl->AddRect(bmin, bmax, colour::kGrid);
  for (std::size_t i = 0; i < lines.size(); ++i)
    draw_text(dl, style, ImVec2(bmin.x + pad, bmin.y + pad + row * float(i)), lines[i].second, lines[i].first);
  dl->PopClipRect();
}

PlotLayout draw_plot(ImDrawList* dl, ImVec2 min, ImVec2 max, const PlotSpec& spec, const ViewStyle& style,
                     std::optional<double> hover_x) {
  const PlotLayout l = layout_plot(spec, min, max, style);
  dl->PushClipRect(min, max, true);
  draw_plot_frame(dl, l, spec, style);
  draw_plot_series(dl, l, spec, style);
  draw_plot_overlays(dl, l, spec, style);
  if (hover_x) draw_hover(dl, l, spec, style, *hover_x);
  dl->PopClipRect();
  return l;
}

}  // namespace gyropanel::views
