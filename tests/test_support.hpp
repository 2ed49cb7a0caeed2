#pragma once
// Shared helpers for the test programs.
#include <string>

namespace gyropanel::test {

inline std::string source_path(const std::string& relative) {
  return std::string(GYROPANEL_SOURCE_DIR) + "/" + relative;
}
inline std::string flight_path(const std::string& name) { return source_path("flights/" + name); }
inline std::string exe_path() { return GYROPANEL_EXE; }

}  // namespace gyropanel::test
