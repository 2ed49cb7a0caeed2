#pragma once
// gyropanel render: the panel (or one instrument) at a time, a PNG sequence, or one analysis
// view, drawn offscreen by the same code as the window. No display needed.
#include "gyropanel/cli/requests.hpp"

namespace gyropanel::render {

// Checks the request's options, simulates the flight and writes the PNG(s); returns an exit
// status (cli/exit_codes.hpp), with the reason on stderr for anything but 0.
int run_render(const cli::RenderRequest& request);

}  // namespace gyropanel::render
