// Lesson results on disk: their folder, their names, one written, the recent ones listed.
#include "gyropanel/session/lesson_results.hpp"

#include <algorithm>
#include <cstdlib>
#include <ctime>
#include <filesystem>

#include "gyropanel/document/atomic_file.hpp"
#include "gyropanel/lesson/json_reader.hpp"
#include "gyropanel/model/number_text.hpp"

namespace gyropanel::session {

namespace fs = std::filesystem;

std::string results_dir() {
  const char* xdg = std::getenv("XDG_DATA_HOME");
  if (xdg && *xdg && xdg[0] == '/') return std::string(xdg) + "/gyropanel/results";
  const char* home = std::getenv("HOME");
  if (home && *home) return std::string(home) + "/.local/share/gyropanel/results";
  return {};
}

namespace {

std::string utc_format(std::int64_t unix_ms, const char* format) {
  const std::time_t t = std::time_t(unix_ms >= 0 ? unix_ms / 1000 : (unix_ms - 999) / 1000);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, format, &tm);
  return buf;
}

}  // namespace

std::string utc_stamp(std::int64_t unix_ms) { return utc_format(unix_ms, "%Y%m%dT%H%M%SZ"); }
std::string utc_date(std::int64_t unix_ms) { return utc_format(unix_ms, "%Y-%m-%dT%H:%M:%SZ"); }

ResultWrite write_result(const std::string& path, const std::string& text) {
  ResultWrite r;
  r.path = path;
  std::error_code ec;
  if (fs::exists(path, ec)) {
    r.message = path + " exists already; a result is never written over another";
    return r;
  }
  const fs::path folder = fs::path(path).parent_path();
  if (!folder.empty()) fs::create_directories(folder, ec);
  if (ec) {
    r.message = "cannot create " + folder.string() + ": " + ec.message();
    return r;
  }
  SaveOptions options;
  options.keep_backup = false;
  const SaveResult saved = save_file_atomically(path, text, options);
  r.ok = saved.ok;
  r.message = saved.message;
  return r;
}

namespace {

RecentResult read_recent(const fs::path& file) {
  RecentResult r{file.string(), file.filename().string(), "", ""};
  const ReadResult bytes = read_whole_file(file.string(), std::size_t(1) << 20);
  lesson::json::ParseError error;
  const std::optional<lesson::json::Value> doc = bytes.ok ? lesson::json::parse(bytes.bytes, error) : std::nullopt;
  if (!doc || doc->type != lesson::json::Value::Type::Object) return r;
  const auto* title = doc->member("title");
  const auto* score = doc->member("score");
  const auto* max = doc->member("max");
  const auto* date = doc->member("date");
  if (title && title->type == lesson::json::Value::Type::String) r.title = title->string;
  if (score && max && score->type == lesson::json::Value::Type::Number && max->type == score->type)
    r.score = number_text(score->number) + " of " + number_text(max->number);
  if (date && date->type == lesson::json::Value::Type::String) r.date = date->string;
  return r;
}

// The stamp in "<lesson>-<stamp>.json": its last 16 characters before ".json".
std::string stamp_of(const fs::path& file) {
  const std::string stem = file.stem().string();
  return stem.size() >= 16 ? stem.substr(stem.size() - 16) : stem;
}

}  // namespace

std::vector<RecentResult> recent_results(const std::string& dir, std::size_t limit) {
  std::vector<fs::path> files;
  std::error_code ec;
  if (!dir.empty())
    for (const fs::directory_entry& e : fs::directory_iterator(dir, ec))
      if (e.path().extension() == ".json" && e.is_regular_file(ec)) files.push_back(e.path());
  std::sort(files.begin(), files.end(), [](const fs::path& a, const fs::path& b) {
    return stamp_of(a) != stamp_of(b) ? stamp_of(a) > stamp_of(b) : a > b;
  });
  if (files.size() > limit) files.resize(limit);
  std::vector<RecentResult> out;
  for (const fs::path& f : files) out.push_back(read_recent(f));
  return out;
}

}  // namespace gyropanel::session
