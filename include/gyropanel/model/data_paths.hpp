#pragma once
// Where the bundled data (flights, aircraft profiles, lessons) is found on disk, relative to the
// running program so that a build folder, an install and a moved install all work
// (docs/packaging.md). The flights and the default profile are also compiled in (embedded.hpp);
// this is for what is read from files, such as the lessons.
#include <filesystem>
#include <optional>
#include <string>

namespace gyropanel {

// The data folder, the first of these that exists:
//   $GYROPANEL_DATA_DIR (when set and not empty);
//   PROGRAM_DIR/share/gyropanel (a build folder: CMake links it to the source tree);
//   PROGRAM_DIR/../share/gyropanel (an install: bin/gyropanel and share/gyropanel/).
// Nothing when none does.
std::optional<std::filesystem::path> data_dir();

// The same lookup for a program at program_path, with the given value of $GYROPANEL_DATA_DIR
// (empty: unset); data_dir() is this for /proc/self/exe.
std::optional<std::filesystem::path> data_dir_for(const std::filesystem::path& program_path,
                                                  const std::string& env_value);

// A bundled lesson by name ("static-blockage" or "static-blockage.toml"): its file in
// DATA_DIR/lessons/, when the name is a plain name (no folder) and the file exists.
std::optional<std::filesystem::path> bundled_lesson(const std::string& name);

}  // namespace gyropanel
