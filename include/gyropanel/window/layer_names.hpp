#pragma once
// The names the window takes from the layers below it (render's and session's), so that the
// window's code reads as it did when they all shared one namespace.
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
using session::remove_recent_file;
using session::ReplayClock;
using session::save_settings;
using session::Settings;
using session::settings_path;
using session::SimResult;
using session::speed_label;

using render::analysis_view_tab;
using render::analysis_views;
using render::AnalysisView;
using render::build_view_data;
using render::convergence_steps_for;
using render::CrispLines;
using render::PanelPainter;
using render::view_data_of;
using render::ViewData;

}  // namespace gyropanel::window
