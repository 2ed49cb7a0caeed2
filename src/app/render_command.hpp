#pragma once
#include "cli.hpp"

namespace gyropanel::app {
cli::CommandRegistrar render_command();
}
