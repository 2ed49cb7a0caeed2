#include "gyropanel/render/analysis_views.hpp"

#include <algorithm>
#include <cmath>

#include "gyropanel/model/convergence.hpp"

namespace gyropanel::render {

namespace {
struct Named {
  AnalysisView view;
  const char* name;
  const char* tab;
};
constexpr Named kViews[] = {
    {AnalysisView::Path, "path", "Path"},
    {AnalysisView::Speed, "speed", "Speed"},
    {AnalysisView::Displacement, "displacement", "Displacement"},
    {AnalysisView::Convergence, "convergence", "Convergence"},
};
}  // namespace

std::optional<AnalysisView> parse_analysis_view(std::string_view name) {
  for (const Named& n : kViews)
    if (name == n.name) return n.view;
  return std::nullopt;
}

const char* analysis_view_name(AnalysisView view) {
  for (const Named& n : kViews)
    if (n.view == view) return n.name;
  return "";
}

const char* analysis_view_tab(AnalysisView view) {
  for (const Named& n : kViews)
    if (n.view == view) return n.tab;
  return "";
}

ViewData make_view_data(const Trajectory& trajectory) {
  return ViewData{views::make_flight_series(trajectory), views::make_path_data(trajectory)};
}

std::shared_ptr<const session::TrajectoryViews> build_view_data(const Trajectory& trajectory) {
  return std::make_shared<const ViewData>(make_view_data(trajectory));
}

const ViewData* view_data_of(const session::FlightSession& session) {
  return static_cast<const ViewData*>(session.views.get());
}

const std::vector<AnalysisView>& analysis_views() {
  static const std::vector<AnalysisView> kAll{AnalysisView::Path, AnalysisView::Speed, AnalysisView::Displacement,
                                              AnalysisView::Convergence};
  return kAll;
}

std::vector<int> convergence_steps_for(const FlightPlan& plan, Integrator integrator) {
  constexpr long long kSeedSweepSteps = 3000LL * 3001 / 2;  // 1 + 2 + ... + 3000
  constexpr long long kBudget = 200'000'000;
  if (integrator == Integrator::Euler || (long long)plan.maneuver_count() * kSeedSweepSteps <= kBudget)
    return seed_step_sweep();
  std::string error;
  return parse_step_list("1:3000:60", error).value_or(std::vector<int>{1, 10, 100, 1000});
}

float view_font_px(int width, int height) {
  const float s = std::min(float(width) / 1280.0f, float(height) / 800.0f);
  return std::clamp(std::round(15.0f * s), 11.0f, 40.0f);
}

void draw_analysis_view(ImDrawList* dl, ImVec2 min, ImVec2 max, AnalysisView view, const Trajectory& trajectory,
                        const ViewData& data, std::optional<double> at_s, const ConvergenceStudy* study,
                        const views::ViewStyle& style, const std::vector<Vec3>* recorded) {
  switch (view) {
    case AnalysisView::Speed:
    case AnalysisView::Displacement: {
      views::TimePlotInput in;
      in.series = &data.series;
      in.kind = view == AnalysisView::Speed ? views::TimePlotKind::Speed : views::TimePlotKind::Displacement;
      in.replay_t_s = at_s;
      views::draw_time_plot_view(dl, min, max, in, views::TimePlotState{}, style);
      break;
    }
    case AnalysisView::Path: {
      views::PathViewInput in;
      in.data = &data.path;
      in.recorded = recorded;
      if (at_s) in.aircraft = views::aircraft_at(trajectory, *at_s);
      views::draw_path_view(dl, min, max, in, views::PathViewState{}, style);
      break;
    }
    case AnalysisView::Convergence: {
      if (!study) break;
      views::ConvergenceViewInput in;
      in.study = std::make_shared<const ConvergenceStudy>(*study);
      in.flight_name = views::flight_title(trajectory.plan());
      views::ConvergenceViewState state;
      views::draw_convergence_view(dl, min, max, in, state, style);
      break;
    }
  }
}

}  // namespace gyropanel::render
