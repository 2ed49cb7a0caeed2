#pragma once
// Files compiled into the program (bundled flights, the default aircraft profile).
#include <optional>
#include <string_view>
#include <vector>

namespace gyropanel {

// name is the path in the source tree, e.g. "flights/flight1.csv".
std::optional<std::string_view> embedded_file(std::string_view name);
std::vector<std::string_view> embedded_file_names();

}  // namespace gyropanel
