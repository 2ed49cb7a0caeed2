#pragma once
// The analysis views (src/views/, the seed's Figures 11-17) as the app uses them: the side
// pane's tabs Path, Speed, Displacement and Convergence, and `gyropanel render --view`, both
// through the same draw calls.
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <imgui.h>

#include "gyropanel/session/flight_session.hpp"
#include "gyropanel/views/convergence_view.hpp"
#include "gyropanel/views/path_view.hpp"
#include "gyropanel/views/time_plots_view.hpp"

namespace gyropanel::render {

enum class AnalysisView { Path, Speed, Displacement, Convergence };

// What the analysis views draw, built once per trajectory (off the UI thread, through the
// session's ViewsBuilder).
struct ViewData : session::TrajectoryViews {
  ViewData(views::FlightSeries s, views::PathData p) : series(std::move(s)), path(std::move(p)) {}
  views::FlightSeries series;  // speed and displacement over time
  views::PathData path;        // the thinned path
};
ViewData make_view_data(const Trajectory& trajectory);
// make_view_data as the session's ViewsBuilder.
std::shared_ptr<const session::TrajectoryViews> build_view_data(const Trajectory& trajectory);
// The views' data a session carries (built by build_view_data), or null before it came.
const ViewData* view_data_of(const session::FlightSession& session);

std::optional<AnalysisView> parse_analysis_view(std::string_view name);  // "path", "speed", ...
const char* analysis_view_name(AnalysisView view);                       // "path"
const char* analysis_view_tab(AnalysisView view);                        // "Path"
const std::vector<AnalysisView>& analysis_views();

// The n_p of the convergence study: the seed's sweep 1 ... 3000. Euler's costs the same at
// every n_p (closed form), so it is always the whole sweep; a stepped scheme (rk4, exact) gets
// it when it costs at most about 200 million steps, otherwise 60 log-spaced values.
std::vector<int> convergence_steps_for(const FlightPlan& plan, Integrator integrator);

// Lines without anti-aliasing in dl while it lives. SDL's software renderer (the headless
// render, and the window without a GPU) draws ImGui's anti-aliased polylines of many short
// segments beaded (the fringes of neighbouring segments are blended twice) and its textured
// lines (sampled nearest) with stray rows of pixels; plain lines come out solid.
class CrispLines {
 public:
  CrispLines(ImDrawList* dl, bool on = true) : dl_(on ? dl : nullptr), saved_(dl ? dl->Flags : 0) {
    if (dl_) dl_->Flags &= ~(ImDrawListFlags_AntiAliasedLines | ImDrawListFlags_AntiAliasedLinesUseTex);
  }
  ~CrispLines() {
    if (dl_) dl_->Flags = saved_;
  }
  CrispLines(const CrispLines&) = delete;
  CrispLines& operator=(const CrispLines&) = delete;

 private:
  ImDrawList* dl_;
  ImDrawListFlags saved_;
};

// The text size the views use in an image of w x h pixels (15 px at 1280 x 800).
float view_font_px(int width, int height);

// Draws one view of a flight into [min, max] with a fresh view state, as `render --view`
// does. study is needed for Convergence only; at_s puts the replay cursor and the aircraft
// there; recorded (the path view) is the imported track's fixes in the flight's frame.
void draw_analysis_view(ImDrawList* dl, ImVec2 min, ImVec2 max, AnalysisView view, const Trajectory& trajectory,
                        const ViewData& data, std::optional<double> at_s, const ConvergenceStudy* study,
                        const views::ViewStyle& style, const std::vector<Vec3>* recorded = nullptr);

}  // namespace gyropanel::render
