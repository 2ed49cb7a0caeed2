#pragma once
// The typed-path box of the File > Open and Save As dialogs.
#include <cstddef>
#include <string>

#include "gyropanel/session/path_completion.hpp"
#include "gyropanel/window/layer_names.hpp"

namespace gyropanel::window {

// An input box for a path, 36 characters wide, focused and all selected when its dialog
// appears (typing replaces what the box held the last time): Tab
// completes it (directories and .csv files), and when several entries match, the first
// max_listed of them are listed under it. True when Enter was pressed in it.
bool path_box(std::string& path, Completion& completion, std::size_t max_listed);

}  // namespace gyropanel::window
