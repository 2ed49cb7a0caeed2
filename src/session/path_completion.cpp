#include "gyropanel/session/path_completion.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>

namespace gyropanel::session {

namespace fs = std::filesystem;

namespace {

bool ends_with_one_of(const std::string& name, const std::vector<std::string>& extensions) {
  for (const std::string& ext : extensions) {
    if (name.size() <= ext.size()) continue;
    bool same = true;
    for (std::size_t k = 0; k < ext.size() && same; ++k)
      same = std::tolower(static_cast<unsigned char>(name[name.size() - ext.size() + k])) ==
             std::tolower(static_cast<unsigned char>(ext[k]));
    if (same) return true;
  }
  return false;
}

}  // namespace

Completion complete_path(const std::string& typed, const std::vector<std::string>& extensions) {
  Completion c;
  c.completed = typed;
  std::string expanded = typed;
  std::string home_prefix;
  if (expanded.rfind("~/", 0) == 0) {
    if (const char* home = std::getenv("HOME")) {
      home_prefix = home;
      expanded = home_prefix + expanded.substr(1);
    }
  }
  const auto slash = expanded.rfind('/');
  const std::string dir = slash == std::string::npos ? "." : (slash == 0 ? "/" : expanded.substr(0, slash));
  const std::string stem = slash == std::string::npos ? expanded : expanded.substr(slash + 1);
  std::error_code ec;
  fs::directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec);
  if (ec) return c;
  for (const auto& entry : it) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(stem, 0) != 0) continue;
    if (name[0] == '.' && (stem.empty() || stem[0] != '.')) continue;
    std::error_code e2;
    const bool is_dir = entry.is_directory(e2);
    if (!is_dir && !ends_with_one_of(name, extensions)) continue;
    c.candidates.push_back(is_dir ? name + "/" : name);
  }
  std::sort(c.candidates.begin(), c.candidates.end());
  if (c.candidates.empty()) return c;
  std::string common = c.candidates.front();
  for (const auto& cand : c.candidates) {
    std::size_t n = 0;
    while (n < common.size() && n < cand.size() && common[n] == cand[n]) ++n;
    common.resize(n);
  }
  const std::string typed_dir = slash == std::string::npos ? "" : typed.substr(0, typed.rfind('/') + 1);
  if (common.size() > stem.size()) c.completed = typed_dir + common;
  return c;
}

}  // namespace gyropanel::session
