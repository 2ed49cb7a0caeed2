#pragma once
// The convergence view (the seed's Figures 15-17): the final displacement along x, y and z
// against n_p on a log axis, for the chosen scheme, each with the exact (closed-form) value as
// a dashed reference line, the observed order, and a progress bar while the study runs.
#include <memory>
#include <optional>
#include <string>

#include <imgui.h>

#include "gyropanel/model/convergence.hpp"
#include "gyropanel/views/plot.hpp"
#include "gyropanel/views/pointer.hpp"

namespace gyropanel::views {

// The study as plot series: n_p ascending (any step-list order), final x, y, z in metres.
struct ConvergenceSeries {
  std::shared_ptr<const std::vector<double>> n_p;
  SampledSeries x_m, y_m, z_m;
};
ConvergenceSeries make_convergence_series(const ConvergenceStudy& study);

struct ConvergenceViewInput {
  std::shared_ptr<const ConvergenceStudy> study;  // job.snapshot(), or a run_convergence result
  std::optional<ConvergenceProgress> status;      // the job's progress; a progress bar while running
  std::string flight_name;
};

struct ConvergenceViewState {
  // Series rebuilt only when the study changes (the job publishes a new snapshot).
  std::shared_ptr<const ConvergenceStudy> cached_study;
  ConvergenceSeries series;
  std::optional<double> hover_np;
};

// "observed order 1.00" / "observed order: none (error at rounding level)" / while running.
std::string order_text(const ConvergenceViewInput& in);

// The three plot specs (x, y, z), reading the state's cached series.
std::vector<PlotSpec> convergence_specs(const ConvergenceViewInput& in, const ConvergenceViewState& state);

// Where the header (title, order, progress bar) and the three plots go.
struct ConvergenceLayout {
  ImVec2 header_min, header_max;
  ImVec2 bar_min, bar_max;  // the progress bar, inside the header
  ImVec2 plot_min[3], plot_max[3];
};
ConvergenceLayout layout_convergence_view(ImVec2 min, ImVec2 max, const ViewStyle& style = {});
// The three plots exactly as drawn (their left margins aligned).
std::vector<PlotLayout> layout_convergence_plots(ImVec2 min, ImVec2 max, const ConvergenceViewInput& in,
                                                 const ConvergenceViewState& state, const ViewStyle& style = {});

// Drawing; state is updated only to cache the series.
void draw_convergence_view(ImDrawList* dl, ImVec2 min, ImVec2 max, const ConvergenceViewInput& in,
                           ConvergenceViewState& state, const ViewStyle& style = {});

// Hover read-out of the n_p under the pointer (nothing to seek here).
void handle_convergence_input(ImVec2 min, ImVec2 max, const PointerInput& pointer, const ConvergenceViewInput& in,
                              ConvergenceViewState& state, const ViewStyle& style = {});
void convergence_view_widget(const char* id, ImVec2 size_px, const ConvergenceViewInput& in,
                             ConvergenceViewState& state, const ViewStyle& style = {});

}  // namespace gyropanel::views
