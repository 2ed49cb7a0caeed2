#pragma once
// Shared helpers for the test programs.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>

namespace gyropanel::test {

inline std::string source_path(const std::string& relative) {
  return std::string(GYROPANEL_SOURCE_DIR) + "/" + relative;
}
inline std::string flight_path(const std::string& name) { return source_path("flights/" + name); }
inline std::string exe_path() { return GYROPANEL_EXE; }

// A whole file's bytes ("" when it cannot be read), and a file written with exactly these bytes.
inline std::string read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
inline void write_bytes(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

// Width and height from a PNG's IHDR chunk; {0, 0} when it is no PNG.
inline std::pair<int, int> png_size(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  unsigned char h[24] = {};
  f.read(reinterpret_cast<char*>(h), 24);
  if (!f || h[1] != 'P' || h[2] != 'N' || h[3] != 'G') return {0, 0};
  const auto be = [&](int i) { return (h[i] << 24) | (h[i + 1] << 16) | (h[i + 2] << 8) | h[i + 3]; };
  return {be(16), be(20)};
}

}  // namespace gyropanel::test
