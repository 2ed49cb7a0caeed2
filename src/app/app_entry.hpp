#pragma once
// What the app library offers main(): the cockpit window and the headless commands that need
// the drawing code (render).
#include <vector>

#include "cli.hpp"

namespace gyropanel::app {

// `gyropanel [FLIGHT.csv] [--aircraft FILE]`: opens the cockpit window. With no display it
// prints one line pointing to the headless commands and returns 2.
int run_cockpit(int argc, char** argv);

// Subcommands implemented by the app library (render).
std::vector<cli::CommandRegistrar> headless_commands();

}  // namespace gyropanel::app
