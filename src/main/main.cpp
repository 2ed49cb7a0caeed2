// gyropanel: headless subcommands, or the cockpit window. The command line is parsed and the
// choice made in the cli layer, before any window or display is touched, so CI never needs one.
// The window and `render` live in a module (gyropanel-gui.so) loaded only when one is asked
// for: the headless commands start without SDL.
#include <dlfcn.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>

#include "gyropanel/cli/cli.hpp"
#include "gyropanel/cli/exit_codes.hpp"
#ifdef GYROPANEL_HAVE_APP
#include "gyropanel/main/gui_module_abi.hpp"
#endif

namespace {

#ifdef GYROPANEL_HAVE_APP
namespace fs = std::filesystem;

struct GuiModule {
  gyropanel::main::RunCockpitFn run_cockpit = nullptr;
  gyropanel::main::RunRenderFn run_render = nullptr;
};

// Next to the program (the build folder), or in the install's module folder: LIBDIR/gyropanel,
// given relative to the program's folder (GYROPANEL_MODULE_RELDIR, e.g. ../lib/gyropanel), so
// a moved install still finds it.
fs::path module_beside_program() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  const fs::path dir = ec ? fs::path(".") : exe.parent_path();
  const fs::path beside = dir / "gyropanel-gui.so";
  if (fs::exists(beside, ec)) return beside;
  return dir / GYROPANEL_MODULE_RELDIR / "gyropanel-gui.so";
}

// Loaded once, on first use; nothing (with the reason on stderr) when it cannot be.
const GuiModule* gui_module() {
  static const GuiModule* loaded = []() -> const GuiModule* {
    const fs::path path = module_beside_program();
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      std::fprintf(stderr, "gyropanel: cannot load the window and the renderer: %s\n", dlerror());
      return nullptr;
    }
    const auto abi = reinterpret_cast<gyropanel::main::GuiAbiFn>(dlsym(handle, "gyropanel_gui_abi"));
    static GuiModule m;
    m.run_cockpit = reinterpret_cast<gyropanel::main::RunCockpitFn>(dlsym(handle, "gyropanel_gui_run_cockpit"));
    m.run_render = reinterpret_cast<gyropanel::main::RunRenderFn>(dlsym(handle, "gyropanel_gui_run_render"));
    if (!abi || !m.run_cockpit || !m.run_render || abi() != gyropanel::main::gui_module_abi()) {
      std::fprintf(stderr, "gyropanel: %s is not this program's module (%s; this program is %s)\n", path.c_str(),
                   abi ? abi() : "no version", gyropanel::main::gui_module_abi().c_str());
      return nullptr;
    }
    return &m;
  }();
  return loaded;
}
#endif

}  // namespace

int main(int argc, char** argv) {
  gyropanel::cli::Frontends frontends;
#ifdef GYROPANEL_HAVE_APP
  frontends.cockpit = [](const gyropanel::cli::CockpitRequest& r) {
    const GuiModule* gui = gui_module();
    return gui ? gui->run_cockpit(&r) : gyropanel::cli::kExitUsage;
  };
  frontends.render = [](const gyropanel::cli::RenderRequest& r) {
    const GuiModule* gui = gui_module();
    return gui ? gui->run_render(&r) : gyropanel::cli::kExitUsage;
  };
#endif
  return gyropanel::cli::run_command_line(argc, argv, frontends);
}
