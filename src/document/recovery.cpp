// Recovery files: a small length-prefixed format written with save_file_atomically, and
// flock()-ed session locks telling a crashed session's file from a running one's.
//
//   gyropanel recovery 1\n
//   path <bytes>\n<path>\n
//   written_unix_ns <n>\n
//   text <bytes>\n<text>
#include "gyropanel/document/recovery.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <filesystem>
#include <string_view>

#include "gyropanel/document/atomic_file.hpp"
#include "gyropanel/document/file_watch.hpp"

namespace gyropanel {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kMagic = "gyropanel recovery 1\n";
constexpr std::string_view kSuffix = ".recovery";
constexpr std::size_t kMaxRecoveryBytes = std::size_t(80) << 20;

std::int64_t unix_ns_now() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

std::string absolute(const std::string& path) {
  if (path.empty()) return {};
  std::error_code ec;
  const fs::path p = fs::absolute(path, ec);
  return ec ? path : p.lexically_normal().string();
}

std::string encode(const std::string& document_path, std::int64_t written_ns, std::string_view text) {
  std::string out(kMagic);
  out += "path " + std::to_string(document_path.size()) + "\n" + document_path + "\n";
  out += "written_unix_ns " + std::to_string(written_ns) + "\n";
  out += "text " + std::to_string(text.size()) + "\n";
  out += text;
  return out;
}

// Reads "<key> <number>\n" at `s`.
bool take_number(std::string_view& s, std::string_view key, std::int64_t& value) {
  if (!s.starts_with(key) || s.size() <= key.size() || s[key.size()] != ' ') return false;
  s.remove_prefix(key.size() + 1);
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || end == s.data() + s.size() || *end != '\n' || value < 0) return false;
  s.remove_prefix(std::size_t(end - s.data()) + 1);
  return true;
}

std::optional<RecoveryEntry> decode(std::string_view s) {
  if (!s.starts_with(kMagic)) return std::nullopt;
  s.remove_prefix(kMagic.size());
  RecoveryEntry e;
  std::int64_t n = 0;
  if (!take_number(s, "path", n) || std::size_t(n) + 1 > s.size() || s[std::size_t(n)] != '\n') return std::nullopt;
  e.document_path = std::string(s.substr(0, std::size_t(n)));
  s.remove_prefix(std::size_t(n) + 1);
  if (!take_number(s, "written_unix_ns", e.written_unix_ns)) return std::nullopt;
  if (!take_number(s, "text", n) || std::size_t(n) != s.size()) return std::nullopt;  // cut short
  e.text = std::string(s);
  return e;
}

// A session is running while it holds the flock on its lock file.
bool session_running(const std::string& lock_file) {
  const int fd = ::open(lock_file.c_str(), O_RDWR | O_CLOEXEC);
  if (fd < 0) return false;  // removed when the session ended
  const bool locked = ::flock(fd, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);  // also releases our lock if we got it
  return locked;
}

}  // namespace

std::string RecoveryStore::default_dir() {
  const char* state = std::getenv("XDG_STATE_HOME");
  if (state && *state == '/') return std::string(state) + "/gyropanel/recovery";
  const char* home = std::getenv("HOME");
  return std::string(home && *home ? home : ".") + "/.local/state/gyropanel/recovery";
}

RecoveryStore::RecoveryStore(std::string dir, std::chrono::milliseconds interval)
    : dir_(std::move(dir)), interval_(interval) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::replace, ec);  // edits are private
  session_ =
      std::to_string(::getpid()) + "-" + std::to_string(std::chrono::steady_clock::now().time_since_epoch().count());
  file_ = dir_ + "/" + session_ + std::string(kSuffix);
  lock_file_ = dir_ + "/" + session_ + ".lock";
  lock_fd_ = ::open(lock_file_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0600);
  if (lock_fd_ >= 0 && ::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(lock_fd_);
    lock_fd_ = -1;
  }
}

RecoveryStore::~RecoveryStore() {
  ::unlink(lock_file_.c_str());  // no lock file: not running, for find_recoverable
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

bool RecoveryStore::maybe_write(Clock::time_point now, const TableDocument& doc, bool dirty) {
  if (!dirty) {
    if (written_hash_) discard();
    return false;
  }
  if (last_write_ && now - *last_write_ < interval_) return false;
  const std::string text = doc.serialize();
  const std::uint64_t hash = content_hash(encode(absolute(doc.file_path()), 0, text));
  if (written_hash_ == hash) return false;
  last_write_ = now;
  return write(doc);
}

bool RecoveryStore::write_now(const TableDocument& doc) {
  last_write_ = Clock::now();
  return write(doc);
}

bool RecoveryStore::write(const TableDocument& doc) {
  const std::string path = absolute(doc.file_path());
  const std::string text = doc.serialize();
  std::error_code ec;
  fs::create_directories(dir_, ec);
  SaveOptions options;
  options.keep_backup = false;
  const SaveResult r = save_file_atomically(file_, encode(path, unix_ns_now(), text), options);
  if (!r.ok) {
    last_error_ = r.message;
    return false;
  }
  last_error_.clear();
  written_hash_ = content_hash(encode(path, 0, text));
  return true;
}

void RecoveryStore::discard() {
  ::unlink(file_.c_str());
  written_hash_.reset();
  last_write_.reset();
}

std::vector<RecoveryEntry> RecoveryStore::find_recoverable() const {
  std::vector<RecoveryEntry> found;
  std::vector<fs::path> locks;
  std::error_code ec;
  for (fs::directory_iterator it(dir_, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::path& p = it->path();
    if (p.extension() == ".lock" && p.stem() != session_) locks.push_back(p);
    if (p.extension() != kSuffix || p.stem() == session_) continue;
    const std::string lock = dir_ + "/" + p.stem().string() + ".lock";
    if (session_running(lock)) continue;
    const ReadResult r = read_whole_file(p.string(), kMaxRecoveryBytes);
    if (!r.ok) continue;
    std::optional<RecoveryEntry> e = decode(r.bytes);
    if (!e) continue;  // not ours, or damaged: left for a person to look at
    e->recovery_file = p.string();
    bool stale = false;
    if (!e->document_path.empty()) {
      const FileStamp disk = stamp_of(e->document_path);
      stale = disk.exists && disk.mtime_ns > e->written_unix_ns;  // saved since
      if (disk.exists && !stale) {
        const ReadResult now = read_whole_file(e->document_path, kMaxRecoveryBytes);
        stale = now.ok && now.bytes == e->text;  // nothing to recover
      }
    }
    if (stale) {  // a dead session's edits that are on disk already: of no use to anyone
      ::unlink(p.c_str());
      ::unlink(lock.c_str());
      continue;
    }
    found.push_back(std::move(*e));
  }
  // Locks of sessions that died with nothing to recover. A young lock may be a starting
  // session's, between creating its lock file and taking the lock: left alone.
  const auto now = fs::file_time_type::clock::now();
  for (const fs::path& lock : locks) {
    fs::path recovery = lock;
    recovery.replace_extension(kSuffix);
    if (fs::exists(recovery, ec) || session_running(lock.string())) continue;
    const auto written = fs::last_write_time(lock, ec);
    if (!ec && now - written > kStartingLockAge) ::unlink(lock.c_str());
  }
  std::sort(found.begin(), found.end(),
            [](const RecoveryEntry& a, const RecoveryEntry& b) { return a.written_unix_ns > b.written_unix_ns; });
  return found;
}

bool RecoveryStore::remove(const RecoveryEntry& entry) {
  if (entry.recovery_file.empty()) return false;
  const fs::path p(entry.recovery_file);
  const std::string lock = (p.parent_path() / (p.stem().string() + ".lock")).string();
  const bool removed = ::unlink(entry.recovery_file.c_str()) == 0;
  if (!session_running(lock)) ::unlink(lock.c_str());
  return removed;
}

}  // namespace gyropanel
