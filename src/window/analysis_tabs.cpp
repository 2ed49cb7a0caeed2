// The side pane's analysis tabs (the seed's Figures 11-17): speed and displacement over time,
// the path, and the convergence study, which session::FlightConvergence runs in the background
// for the flight shown.
#include <optional>

#include <imgui.h>

#include "gyropanel/window/cockpit.hpp"
#include "gyropanel/window/editor_panel.hpp"

namespace gyropanel::window {

namespace {

views::ViewStyle view_style(const Cockpit& app) {
  ImFont* font = app.display.painter ? app.display.painter->fonts().ui() : nullptr;
  return views::ViewStyle{font, font ? font->FontSize : ImGui::GetFontSize()};
}

// Speed or displacement per axis over time; a click seeks there.
std::optional<double> time_plot_tab(Cockpit& app, const ViewData& data, bool speed) {
  AnalysisPaneState& a = app.analysis;
  bool& stacked = speed ? a.speed_stacked : a.displacement_stacked;
  ImGui::Checkbox("One plot per axis", &stacked);
  ImGui::SameLine();
  ImGui::TextDisabled("click: seek, wheel: zoom, double-click: the whole flight");
  views::TimePlotInput in;
  in.series = &data.series;
  in.kind = speed ? views::TimePlotKind::Speed : views::TimePlotKind::Displacement;
  in.arrangement = stacked ? views::TimePlotArrangement::Stacked : views::TimePlotArrangement::Combined;
  in.replay_t_s = app.replay.clock.time();
  const CrispLines crisp(ImGui::GetWindowDrawList(), app.display.software_renderer);
  return views::time_plot_widget(speed ? "##speed" : "##displacement", ImGui::GetContentRegionAvail(), in,
                                 speed ? a.speed : a.displacement, view_style(app));
}

// The path in top, side and 3D views, with an imported track's fixes.
std::optional<double> path_tab(Cockpit& app, const ViewData& data) {
  AnalysisPaneState& a = app.analysis;
  ImGui::Checkbox("3D only", &a.path_3d_only);
  ImGui::SameLine();
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
  ImGui::TextWrapped("3D: drag to orbit, wheel to zoom, double-click resets; click the path to seek");
  ImGui::PopStyleColor();
  views::PathViewInput in;
  in.data = &data.path;
  in.aircraft = views::aircraft_at(*app.replay.session->trajectory, app.replay.clock.time());
  in.panels = a.path_3d_only ? views::k3dPanel : views::kAllPanels;
  in.recorded = app.recorded_fixes();
  if (!a.recorded_note.empty()) ImGui::TextDisabled("%s", a.recorded_note.c_str());
  const CrispLines crisp(ImGui::GetWindowDrawList(), app.display.software_renderer);
  return views::path_view_widget("##path", ImGui::GetContentRegionAvail(), in, a.path, view_style(app));
}

// The scheme box: the one chosen in the tab, else the command line's --integrator.
Integrator convergence_controls(Cockpit& app) {
  AnalysisPaneState& a = app.analysis;
  int scheme = a.integrator >= 0 ? a.integrator : int(app.replay.sim.integrator);
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6.0f);
  if (ImGui::BeginCombo("scheme", integrator_name(Integrator(scheme)))) {
    for (Integrator i : {Integrator::Euler, Integrator::Rk4, Integrator::Exact})
      if (ImGui::Selectable(integrator_name(i), int(i) == scheme)) a.integrator = scheme = int(i);
    ImGui::EndCombo();
  }
  return Integrator(scheme);
}

// The study of the flight shown against n_p, restarted when the flight or the scheme changes.
void convergence_tab(Cockpit& app) {
  const FlightSession& s = *app.replay.session;
  session::FlightConvergence& study = app.analysis.study;
  study.follow(s.trajectory, s.preview, convergence_controls(app), convergence_steps_for);
  const ConvergenceProgress st = study.poll();
  ImGui::SameLine();
  if (st.running()) {
    if (ImGui::Button("Stop")) study.cancel();
  } else if (ImGui::Button("Run again")) {
    study.run_again();
  }
  ImGui::SameLine();
  ImGui::TextDisabled("%zu of %zu n_p, one background thread", st.rows_done, st.rows_total);
  views::ConvergenceViewInput in;
  in.study = study.snapshot();
  in.status = st;
  in.flight_name = views::flight_title(s.plan());
  if (!in.study) {
    ImGui::TextDisabled("Starting the study...");
    return;
  }
  const CrispLines crisp(ImGui::GetWindowDrawList(), app.display.software_renderer);
  views::convergence_view_widget("##convergence", ImGui::GetContentRegionAvail(), in, app.analysis.convergence,
                                 view_style(app));
}

// In a lesson the views would show what is to come (the whole flight's plots and path): they open
// at the debrief, built then from the lesson's own flight.
bool lesson_views_ready(Cockpit& app) {
  if (!app.lesson_pane.run) return true;
  if (!app.lesson_pane.debrief) {
    ImGui::TextDisabled("In a lesson the views open at the debrief: they would show what is to come.");
    return false;
  }
  if (!app.replay.session->views) app.replay.session->views = build_view_data(*app.replay.session->trajectory);
  return true;
}

}  // namespace

void draw_analysis_tab(Cockpit& app, AnalysisView view) {
  app.editor_pane.editor->want_view_data(build_view_data);  // from now on every simulation builds them
  if (!lesson_views_ready(app)) return;
  if (!app.replay.session || !app.replay.session->views) {
    ImGui::TextDisabled("Preparing the view...");
    return;
  }
  const ViewData& data = *view_data_of(*app.replay.session);
  std::optional<double> seek;
  switch (view) {
    case AnalysisView::Speed: seek = time_plot_tab(app, data, true); break;
    case AnalysisView::Displacement: seek = time_plot_tab(app, data, false); break;
    case AnalysisView::Path: seek = path_tab(app, data); break;
    case AnalysisView::Convergence: convergence_tab(app); break;
  }
  if (seek) app.replay.clock.seek(*seek);
}

}  // namespace gyropanel::window
