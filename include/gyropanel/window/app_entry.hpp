#pragma once
// What the window offers main(): the cockpit, for a command line the cli layer has parsed.
#include "gyropanel/cli/requests.hpp"

namespace gyropanel::window {

// Opens the cockpit window on the request's flight. With no display it prints one line
// pointing to the headless commands and returns 2.
int run_cockpit(const cli::CockpitRequest& request);

}  // namespace gyropanel::window
