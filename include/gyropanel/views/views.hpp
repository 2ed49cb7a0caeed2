#pragma once
// The analysis views of the seed's Figures 11-17, for the app and the headless render
// command. Each view has: data built once per flight, an input struct, a state struct kept by
// the caller between frames, a pure draw_*_view(ImDrawList*, min, max, ...) and an ImGui
// *_widget(...) that adds the mouse and returns a requested replay time. See docs/views.md.
#include "gyropanel/views/convergence_view.hpp"  // Figures 15-17: draw_convergence_view
#include "gyropanel/views/path_view.hpp"         // Figure 13: make_path_data, draw_path_view, path_view_widget
#include "gyropanel/views/plot.hpp"              // the plotting component
#include "gyropanel/views/time_plots_view.hpp"   // Figures 11-12: make_flight_series, draw_speed_view, ...
