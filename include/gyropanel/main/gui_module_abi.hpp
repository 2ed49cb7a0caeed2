#pragma once
// What the program and its drawing module (gyropanel-gui.so) agree on. The module hands back
// its gui_module_abi(); the program refuses a module built from other sources (an older
// install, say), whose request structs might be laid out differently.
#include <string>

#include "gyropanel/cli/requests.hpp"

namespace gyropanel::main {

inline std::string gui_module_abi() {
  return std::string("gyropanel ") + GYROPANEL_VERSION + ", requests " + std::to_string(sizeof(cli::CockpitRequest)) +
         "/" + std::to_string(sizeof(cli::RenderRequest));
}

// The module's entry points (extern "C").
using GuiAbiFn = const char* (*)();
using RunCockpitFn = int (*)(const cli::CockpitRequest*);
using RunRenderFn = int (*)(const cli::RenderRequest*);

}  // namespace gyropanel::main
