#include "gyropanel/views/convergence_view.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace gyropanel::views {
namespace {

struct AxisInfo {
  const char* title;
  const char* name;
  ImU32 colour;
  double (*exact)(const FinalPosition&);
  const SampledSeries ConvergenceSeries::*series;
};

const AxisInfo kAxes[3] = {
    {"x (north)", "x", colour::kNorth, [](const FinalPosition& f) { return f.position.x; }, &ConvergenceSeries::x_m},
    {"y (east)", "y", colour::kEast, [](const FinalPosition& f) { return f.position.y; }, &ConvergenceSeries::y_m},
    {"z (up)", "z", colour::kUp, [](const FinalPosition& f) { return f.position.z; }, &ConvergenceSeries::z_m},
};

void refresh_cache(const ConvergenceViewInput& in, ConvergenceViewState& state) {
  if (state.cached_study == in.study && state.series.n_p) return;
  state.cached_study = in.study;
  state.series = in.study ? make_convergence_series(*in.study) : ConvergenceSeries{};
}

std::vector<std::pair<ImVec2, ImVec2>> plot_rects(const ConvergenceLayout& l) {
  return {{l.plot_min[0], l.plot_max[0]}, {l.plot_min[1], l.plot_max[1]}, {l.plot_min[2], l.plot_max[2]}};
}

}  // namespace

ConvergenceSeries make_convergence_series(const ConvergenceStudy& study) {
  std::vector<std::size_t> order(study.rows.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return study.rows[a].steps < study.rows[b].steps; });
  auto n_p = std::make_shared<std::vector<double>>();
  std::vector<double> x, y, z;
  for (std::size_t i : order) {
    const ConvergenceRow& r = study.rows[i];
    if (!n_p->empty() && n_p->back() == double(r.steps)) continue;  // a repeated n_p
    n_p->push_back(double(r.steps));
    x.push_back(r.result.position.x);
    y.push_back(r.result.position.y);
    z.push_back(r.result.position.z);
  }
  ConvergenceSeries s;
  s.n_p = n_p;
  s.x_m = SampledSeries(n_p, std::move(x));
  s.y_m = SampledSeries(n_p, std::move(y));
  s.z_m = SampledSeries(n_p, std::move(z));
  return s;
}

std::string order_text(const ConvergenceViewInput& in) {
  if (in.status && in.status->running()) return "observed order: computing";
  if (!in.study || in.study->rows.size() < 2) return "observed order: needs two n_p";
  if (in.study->observed_order) return "observed order " + fixed_text(*in.study->observed_order, 2);
  return "observed order: none (error at rounding level)";
}

std::vector<PlotSpec> convergence_specs(const ConvergenceViewInput& in, const ConvergenceViewState& state) {
  std::vector<PlotSpec> specs;
  const char* scheme = in.study ? integrator_name(in.study->integrator) : "";
  for (const AxisInfo& a : kAxes) {
    PlotSpec spec;
    spec.title = std::string("final ") + a.title + " against n_p";
    spec.x = AxisSpec::of("n_p", "", AxisScale::Log10);
    spec.x.readout_decimals = 0;
    spec.y = AxisSpec::of(a.name, "m");
    spec.y.readout_decimals = 2;
    if (state.series.n_p) spec.series.push_back({scheme, &(state.series.*a.series), a.colour});
    if (in.study) {
      const double exact = a.exact(in.study->exact);
      spec.references.push_back({exact, "exact " + fixed_text(exact, 1) + " m", colour::kReference});
    }
    specs.push_back(std::move(spec));
  }
  return specs;
}

ConvergenceLayout layout_convergence_view(ImVec2 min, ImVec2 max, const ViewStyle& style) {
  ConvergenceLayout l;
  const float fp = font_px(style);
  l.header_min = min;
  l.header_max = ImVec2(max.x, std::round(min.y + fp * 2.4f));
  const float bar_w = std::round(std::min(260.0f, (max.x - min.x) * 0.3f));
  l.bar_min = ImVec2(l.header_max.x - 8.0f - bar_w, std::round(min.y + fp * 0.6f));
  l.bar_max = ImVec2(l.header_max.x - 8.0f, std::round(min.y + fp * 1.8f));
  const float h = (max.y - l.header_max.y) / 3.0f;
  for (int i = 0; i < 3; ++i) {
    l.plot_min[i] = ImVec2(min.x, std::round(l.header_max.y + h * float(i)));
    l.plot_max[i] = ImVec2(max.x, std::round(l.header_max.y + h * float(i + 1)));
  }
  return l;
}

std::vector<PlotLayout> layout_convergence_plots(ImVec2 min, ImVec2 max, const ConvergenceViewInput& in,
                                                 const ConvergenceViewState& state, const ViewStyle& style) {
  const ConvergenceLayout l = layout_convergence_view(min, max, style);
  auto specs = convergence_specs(in, state);
  align_left_margins(specs, plot_rects(l), style);
  std::vector<PlotLayout> out;
  for (int i = 0; i < 3; ++i) out.push_back(layout_plot(specs[std::size_t(i)], l.plot_min[i], l.plot_max[i], style));
  return out;
}

void draw_convergence_view(ImDrawList* dl, ImVec2 min, ImVec2 max, const ConvergenceViewInput& in,
                           ConvergenceViewState& state, const ViewStyle& style) {
  refresh_cache(in, state);
  dl->PushClipRect(min, max, true);
  dl->AddRectFilled(min, max, colour::kBackground);
  const ConvergenceLayout l = layout_convergence_view(min, max, style);
  const float fp = font_px(style);

  // Header: what this is, the observed order, and the job's progress.
  std::string title = "Convergence of the final position";
  if (in.study) title.append(" - ").append(integrator_name(in.study->integrator));
  if (!in.flight_name.empty()) title.append(" - ").append(in.flight_name);
  const float text_y = 0.5f * (l.header_min.y + l.header_max.y);
  draw_text(dl, style, ImVec2(min.x + 8.0f, text_y), colour::kText, title, 0.0f, 0.5f);
  const float order_x = min.x + 8.0f + measure_text(style, title).x + 2.0f * fp;
  const bool show_bar = in.status && in.status->state != ConvergenceProgress::State::Done;
  if (!show_bar || order_x + measure_text(style, order_text(in)).x < l.bar_min.x)
    draw_text(dl, style, ImVec2(order_x, text_y), colour::kReference, order_text(in), 0.0f, 0.5f);
  if (show_bar) {
    const ConvergenceProgress& s = *in.status;
    const float f = float(std::clamp(s.progress, 0.0, 1.0));
    dl->AddRectFilled(l.bar_min, l.bar_max, colour::kPlotArea);
    dl->AddRectFilled(l.bar_min, ImVec2(l.bar_min.x + (l.bar_max.x - l.bar_min.x) * f, l.bar_max.y), colour::kProgress);
    dl->AddRect(l.bar_min, l.bar_max, colour::kFrame);
    std::string label = fixed_text(100.0 * s.progress, 0) + " %  (" + std::to_string(s.rows_done) + " / " +
                        std::to_string(s.rows_total) + " n_p)";
    if (s.state == ConvergenceProgress::State::Cancelled) label = "cancelled at " + label;
    draw_text(dl, style, ImVec2(0.5f * (l.bar_min.x + l.bar_max.x), 0.5f * (l.bar_min.y + l.bar_max.y)), colour::kText,
              label, 0.5f, 0.5f);
  }

  auto specs = convergence_specs(in, state);
  align_left_margins(specs, plot_rects(l), style);
  for (int i = 0; i < 3; ++i) draw_plot(dl, l.plot_min[i], l.plot_max[i], specs[std::size_t(i)], style, state.hover_np);
  dl->PopClipRect();
}

void handle_convergence_input(ImVec2 min, ImVec2 max, const PointerInput& pointer, const ConvergenceViewInput& in,
                              ConvergenceViewState& state, const ViewStyle& style) {
  refresh_cache(in, state);
  state.hover_np.reset();
  if (!pointer.hovered) return;
  for (const PlotLayout& pl : layout_convergence_plots(min, max, in, state, style))
    if (auto x = plot_x_at(pl, pointer.pos)) state.hover_np = *x;
}

void convergence_view_widget(const char* id, ImVec2 size_px, const ConvergenceViewInput& in,
                             ConvergenceViewState& state, const ViewStyle& style) {
  ImVec2 min, max;
  const PointerInput pointer = pointer_item(id, size_px, min, max);
  handle_convergence_input(min, max, pointer, in, state, style);
  draw_convergence_view(ImGui::GetWindowDrawList(), min, max, in, state, style);
}

}  // namespace gyropanel::views
