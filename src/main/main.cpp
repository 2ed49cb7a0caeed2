// gyropanel: headless subcommands, or the cockpit window. The choice is made here, before any
// window or display is touched, so CI never needs one.
#include <cstdio>

#include "cli.hpp"
#ifdef GYROPANEL_HAVE_APP
#include "app_entry.hpp"
#endif

int main(int argc, char** argv) {
  std::vector<gyropanel::cli::CommandRegistrar> extra;
#ifdef GYROPANEL_HAVE_APP
  extra = gyropanel::app::headless_commands();
#endif
  if (gyropanel::cli::is_headless_invocation(argc, argv, extra))
    return gyropanel::cli::run_headless(argc, argv, extra);
  if (const auto message = gyropanel::cli::unknown_command_message(argc, argv, extra)) {
    std::fprintf(stderr, "%s\n", message->c_str());
    return gyropanel::cli::kExitUsage;
  }
#ifdef GYROPANEL_HAVE_APP
  return gyropanel::app::run_cockpit(argc, argv);
#else
  std::fprintf(stderr,
               "gyropanel: this build has no cockpit (built with GYROPANEL_BUILD_APP=OFF); "
               "use a headless command: simulate, converge, trace, check (see --help)\n");
  return gyropanel::cli::kExitUsage;
#endif
}
