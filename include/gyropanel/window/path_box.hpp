#pragma once
// The typed-path box of the File > Open and Save As dialogs.
#include <cstddef>
#include <string>
#include <vector>

#include "gyropanel/session/path_completion.hpp"
#include "gyropanel/window/layer_names.hpp"

namespace gyropanel::window {

// What each dialog's Tab offers besides directories: Open takes a table, a lesson or a recorded
// track (imported), Save As writes a table, Export one of its formats.
inline const std::vector<std::string> kOpenFileTypes{".csv", ".toml", ".gpx", ".igc", ".kml", ".acmi"};
inline const std::vector<std::string> kTableFileTypes{".csv"};
inline const std::vector<std::string> kExportFileTypes{".kml", ".gpx", ".igc", ".acmi"};

// An input box for a path, 36 characters wide, focused and all selected when its dialog
// appears (typing replaces what the box held the last time): Tab
// completes it (directories and the files ending in one of file_types), and when several
// entries match, the first max_listed of them are listed under it. True when Enter was pressed in it.
bool path_box(std::string& path, Completion& completion, std::size_t max_listed,
              const std::vector<std::string>& file_types);

}  // namespace gyropanel::window
