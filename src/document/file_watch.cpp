// Polling a file for outside changes: stat first, the content hash to confirm.
#include "gyropanel/document/file_watch.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <utility>

namespace gyropanel {
namespace {

constexpr std::uint64_t kFnvOffset = 0xcbf29ce484222325ull;

std::uint64_t fnv1a(std::uint64_t h, std::string_view bytes) {
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;
  }
  return h;
}

std::int64_t ns(const struct timespec& t) { return std::int64_t(t.tv_sec) * 1'000'000'000 + t.tv_nsec; }

// The hash of the file's bytes, read in chunks (nothing kept); none when unreadable.
std::optional<std::uint64_t> hash_of_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  std::uint64_t h = kFnvOffset;
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ::close(fd);
      if (n < 0) return std::nullopt;
      return h;
    }
    h = fnv1a(h, std::string_view(buf, std::size_t(n)));
  }
}

bool recently_modified(const FileStamp& s) {
  constexpr std::int64_t kWindowNs = 3'000'000'000;
  const std::int64_t now_ns =
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
  return now_ns - s.mtime_ns < kWindowNs;
}

}  // namespace

std::uint64_t content_hash(std::string_view bytes) { return fnv1a(kFnvOffset, bytes); }

FileStamp stamp_of(const std::string& path) {
  struct stat st {};
  if (path.empty() || ::stat(path.c_str(), &st) != 0) return {};
  FileStamp s;
  s.exists = true;
  s.device = std::uint64_t(st.st_dev);
  s.inode = std::uint64_t(st.st_ino);
  s.size_bytes = std::int64_t(st.st_size);
  s.mtime_ns = ns(st.st_mtim);
  s.ctime_ns = ns(st.st_ctim);
  return s;
}

FileWatch::FileWatch(std::string path, int settle_polls) : settle_polls_(settle_polls) { watch(std::move(path)); }

void FileWatch::watch(std::string path) {
  path_ = std::move(path);
  acknowledge_disk();
}

void FileWatch::stop() {
  path_.clear();
  known_ = {};
  known_hash_.reset();
  pending_.reset();
}

void FileWatch::acknowledge(const FileStamp& stamp, std::string_view bytes) {
  known_ = stamp;
  known_hash_ = content_hash(bytes);
  pending_.reset();
}

void FileWatch::acknowledge_disk() {
  pending_.reset();
  known_ = stamp_of(path_);
  known_hash_ = known_.exists ? hash_of_file(path_) : std::nullopt;
}

DiskChange FileWatch::poll() {
  if (path_.empty()) return DiskChange::None;
  const FileStamp now = stamp_of(path_);
  if (now == known_) {
    pending_.reset();
    // File times tick coarsely (a few ms, 2 s on FAT): a rewrite in the same tick with the
    // same size looks the same, so a recently modified file is checked by its bytes too.
    if (!now.exists || !recently_modified(now) || !known_hash_) return DiskChange::None;
    const std::optional<std::uint64_t> hash = hash_of_file(path_);
    if (!hash || *hash == *known_hash_) return DiskChange::None;
    known_hash_ = hash;
    return DiskChange::Modified;
  }
  if (!pending_ || !(*pending_ == now)) {  // new or still changing: wait for it to settle
    pending_ = now;
    pending_polls_ = 0;
  }
  if (pending_polls_++ < settle_polls_) return DiskChange::None;
  pending_.reset();

  const bool existed = known_.exists;
  known_ = now;
  if (!now.exists) {
    known_hash_.reset();
    return existed ? DiskChange::Removed : DiskChange::None;
  }
  const std::optional<std::uint64_t> hash = hash_of_file(path_);
  const bool same = existed && hash && known_hash_ && *hash == *known_hash_;
  known_hash_ = hash;
  return same ? DiskChange::None : DiskChange::Modified;
}

}  // namespace gyropanel
