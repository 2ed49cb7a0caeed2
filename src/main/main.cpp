// gyropanel: headless subcommands, or the cockpit window. The command line is parsed and the
// choice made in the cli layer, before any window or display is touched, so CI never needs one.
#include "gyropanel/cli/cli.hpp"
#ifdef GYROPANEL_HAVE_APP
#include "gyropanel/render/render_command.hpp"
#include "gyropanel/window/app_entry.hpp"
#endif

int main(int argc, char** argv) {
  gyropanel::cli::Frontends frontends;
#ifdef GYROPANEL_HAVE_APP
  frontends.cockpit = gyropanel::app::run_cockpit;
  frontends.render = gyropanel::app::run_render;
#endif
  return gyropanel::cli::run_command_line(argc, argv, frontends);
}
