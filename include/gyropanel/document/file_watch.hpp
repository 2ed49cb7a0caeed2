#pragma once
// Noticing that the open file was changed on disk by someone else (an instructor saved it
// from a spreadsheet), by polling: the app calls poll() about once a second.
//
// A change is what stat() shows (inode, size, modification and change times), confirmed
// by the content: a file touched or chmod-ed but with the same bytes is no change. Our own
// saves are acknowledged with the stamp save_file_atomically returns, so they are never
// reported. A change is reported once it has held still for `settle_polls` polls, so a
// program writing the file in several steps is not caught half way.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace gyropanel {

// What stat() says about a file; equal stamps mean (in practice) the same file content.
struct FileStamp {
  bool exists = false;
  std::uint64_t device = 0;
  std::uint64_t inode = 0;
  std::int64_t size_bytes = 0;
  std::int64_t mtime_ns = 0;  // content changed
  std::int64_t ctime_ns = 0;  // content, name or permissions changed
  bool operator==(const FileStamp&) const = default;
};

FileStamp stamp_of(const std::string& path);  // follows symbolic links; !exists on error

enum class DiskChange {
  None,
  Modified,  // other bytes than we know (it may also have just appeared again)
  Removed,   // deleted or renamed away
};

class FileWatch {
 public:
  FileWatch() = default;  // watches nothing until watch()
  explicit FileWatch(std::string path, int settle_polls = 1);

  // Starts watching `path`, taking what is on disk now as known (after opening it).
  void watch(std::string path);
  void stop();  // a new, unsaved flight: nothing to watch
  const std::string& path() const { return path_; }

  DiskChange poll();

  // Our own save: `stamp` from SaveResult, `bytes` what was written.
  void acknowledge(const FileStamp& stamp, std::string_view bytes);
  // What is on disk now is what the editor has (after reloading it, or after the
  // instructor chose to keep the edits: then the next outside change is reported again).
  void acknowledge_disk();

 private:
  std::string path_;
  int settle_polls_ = 1;
  FileStamp known_;
  std::optional<std::uint64_t> known_hash_;  // of the known content, when read
  std::optional<FileStamp> pending_;         // a change waiting to settle
  int pending_polls_ = 0;
};

// 64-bit FNV-1a of the bytes: cheap change detection, not security.
std::uint64_t content_hash(std::string_view bytes);

}  // namespace gyropanel
