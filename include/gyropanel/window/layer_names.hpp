#pragma once
// The names the window takes from the layers below it. render's are still in gyropanel::app
// (render moves to a namespace of its own separately), so they are named from there as they
// are today.
#include "gyropanel/render/analysis_views.hpp"
#include "gyropanel/render/panel_painter.hpp"
#include "gyropanel/session/convergence_job.hpp"
#include "gyropanel/session/editor_session.hpp"
#include "gyropanel/session/flight_session.hpp"
#include "gyropanel/session/path_completion.hpp"
#include "gyropanel/session/replay_clock.hpp"
#include "gyropanel/session/settings.hpp"

namespace gyropanel::window {

using session::add_recent_file;
using session::complete_path;
using session::Completion;
using session::ConvergenceJob;
using session::EditorSession;
using session::FlightSession;
using session::InstrumentSetup;
using session::kBuiltinFlight;
using session::kEditorMaxSamples;
using session::kPreviewMaxSamples;
using session::load_settings;
using session::ReplayClock;
using session::save_settings;
using session::Settings;
using session::settings_path;
using session::SimResult;
using session::speed_label;

using app::AnalysisView;
using app::analysis_view_tab;
using app::analysis_views;
using app::build_view_data;
using app::convergence_steps_for;
using app::CrispLines;
using app::PanelPainter;
using app::ViewData;
using app::view_data_of;

}  // namespace gyropanel::window
