// The bundled data's folder, found from the running program's own location (data_paths.hpp).
#include "gyropanel/model/data_paths.hpp"

#include <cstdlib>
#include <system_error>

namespace gyropanel {

namespace fs = std::filesystem;

std::optional<fs::path> data_dir_for(const fs::path& program_path, const std::string& env_value) {
  std::error_code ec;
  if (!env_value.empty() && fs::is_directory(env_value, ec)) return fs::path(env_value);
  const fs::path dir = program_path.parent_path();
  // The program's path is canonical (/proc/self/exe), so ".." can be taken lexically.
  for (const fs::path& candidate : {dir / "share" / "gyropanel", dir / ".." / "share" / "gyropanel"})
    if (fs::is_directory(candidate.lexically_normal(), ec)) return candidate.lexically_normal();
  return std::nullopt;
}

std::optional<fs::path> data_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return std::nullopt;
  const char* env = std::getenv("GYROPANEL_DATA_DIR");
  return data_dir_for(exe, env ? env : "");
}

std::optional<fs::path> bundled_lesson(const std::string& name) {
  if (name.empty() || name.find('/') != std::string::npos || name == "." || name == "..") return std::nullopt;
  const std::optional<fs::path> dir = data_dir();
  if (!dir) return std::nullopt;
  fs::path file = *dir / "lessons" / name;
  if (file.extension() != ".toml") file += ".toml";
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return std::nullopt;
  return file;
}

}  // namespace gyropanel
