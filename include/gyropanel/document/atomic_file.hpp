#pragma once
// Whole-file I/O for documents. Saving never loses data: a crash, a kill or a full disk at
// any moment leaves the file either whole as it was or whole as saved, never missing or cut.
//
// save_file_atomically: writes a hidden temporary file in the same folder (created new,
// with the old file's permissions), flushes it to disk, keeps the old version as NAME.bak
// (a hard link, or a copy where links are not supported), renames the temporary file over
// NAME (atomic on POSIX file systems) and flushes the folder. On any failure the temporary
// file is removed, NAME is untouched and the message says what happened and that the edits
// are still in the editor. Temporary files left by a killed save are removed by the next
// save of the same file. Never throws.
#include <sys/types.h>

#include <cstddef>
#include <string>
#include <string_view>

#include "gyropanel/document/file_watch.hpp"

namespace gyropanel {

enum class SaveError {
  None,
  DiskFull,        // ENOSPC, EDQUOT
  ReadOnlyFile,    // the file has no write permission
  ReadOnlyFolder,  // no permission to create a file in its folder
  ReadOnlyDisk,    // EROFS
  IsFolder,        // the path names a folder
  NoFolder,        // the folder does not exist
  Io,              // the disk reported an error (EIO)
  Other,
};

struct SaveResult {
  bool ok = false;
  SaveError error = SaveError::None;
  int error_number = 0;     // errno of the call that failed
  std::string message;      // for the user, naming the file; "" when ok
  std::string saved_path;   // the file written: `path`, or a symbolic link's target
  std::string backup_path;  // where the previous version was kept; "" when none
  FileStamp stamp;          // of the new file, for FileWatch::acknowledge
};

// The system calls that touch the new file, so tests can make any of them fail (a full
// disk, an I/O error, a read-only folder) where the real condition cannot be arranged.
// Same contract as POSIX: -1 and errno on failure.
class SaveIo {
 public:
  virtual ~SaveIo() = default;
  virtual int open(const char* path, int flags, mode_t mode);
  virtual ssize_t write(int fd, const void* data, std::size_t size);
  virtual int fsync(int fd);
  virtual int link(const char* from, const char* to);
  virtual int rename(const char* from, const char* to);
};

struct SaveOptions {
  bool keep_backup = true;  // keep the previous version as NAME.bak
  SaveIo* io = nullptr;     // nullptr: the real system calls
};

SaveResult save_file_atomically(const std::string& path, std::string_view bytes, const SaveOptions& options = {});

std::string backup_path_for(const std::string& path);  // NAME.bak

struct ReadResult {
  bool ok = false;
  std::string bytes;
  int error_number = 0;
  std::string message;  // "cannot read FILE: reason" when !ok
};

// Reads a whole file; one larger than max_bytes is refused.
ReadResult read_whole_file(const std::string& path, std::size_t max_bytes);

}  // namespace gyropanel
