#pragma once
// Where a lesson's results go ($XDG_DATA_HOME/gyropanel/results/, ~/.local/share when
// XDG_DATA_HOME is unset or not absolute), writing one atomically, and the recent ones listed.
#include <cstdint>
#include <string>
#include <vector>

namespace gyropanel::session {

// The folder (not created), or empty when neither XDG_DATA_HOME nor HOME is usable.
std::string results_dir();

// A moment (Unix time, ms) as the result file names it ("20261221T213005Z") and as its date
// says it ("2026-12-21T21:30:05Z").
std::string utc_stamp(std::int64_t unix_ms);
std::string utc_date(std::int64_t unix_ms);

struct ResultWrite {
  bool ok = false;
  std::string path;     // the file written, or the one that could not be
  std::string message;  // why not, for the user, naming the file
};
// Writes `text` to `path` atomically, creating its folder; never over a file that exists.
ResultWrite write_result(const std::string& path, const std::string& text);

struct RecentResult {
  std::string path;
  std::string title;  // the result's title, or the file's name when it cannot be read
  std::string score;  // "3 of 5", or "" when it cannot be read
  std::string date;
};
// The results in `dir`, newest first (by the time in their names), at most `limit`.
std::vector<RecentResult> recent_results(const std::string& dir, std::size_t limit);

}  // namespace gyropanel::session
