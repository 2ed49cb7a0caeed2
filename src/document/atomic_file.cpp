// Crash-safe saving (temporary file, fsync, backup link, rename, fsync of the folder) and
// whole-file reading. See include/gyropanel/document/atomic_file.hpp for the guarantees.
#include "gyropanel/document/atomic_file.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

namespace gyropanel {

int SaveIo::open(const char* path, int flags, mode_t mode) { return ::open(path, flags, mode); }
ssize_t SaveIo::write(int fd, const void* data, std::size_t size) { return ::write(fd, data, size); }
int SaveIo::fsync(int fd) { return ::fsync(fd); }
int SaveIo::link(const char* from, const char* to) { return ::link(from, to); }
int SaveIo::rename(const char* from, const char* to) { return ::rename(from, to); }

namespace {

constexpr const char* kTempTag = ".gyropanel-";  // .NAME.gyropanel-PID-N.tmp
constexpr const char* kTempSuffix = ".tmp";

struct Target {
  std::string path;    // the file to replace
  std::string folder;  // its directory, "." when none
  std::string name;    // its last component
};

Target split(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return {path, ".", path};
  return {path, slash == 0 ? "/" : path.substr(0, slash), path.substr(slash + 1)};
}

class Fd {
 public:
  explicit Fd(int fd = -1) : fd_(fd) {}
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd() { reset(); }
  int get() const { return fd_; }
  void reset() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

 private:
  int fd_;
};

// Removes the temporary file unless the save got as far as renaming it.
class TempFile {
 public:
  TempFile() = default;
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  ~TempFile() {
    if (!path.empty()) ::unlink(path.c_str());
  }
  void keep() { path.clear(); }
  std::string path;
};

bool is_disk_full(int err) { return err == ENOSPC || err == EDQUOT || err == EFBIG; }

class Saver {
 public:
  Saver(const std::string& path, std::string_view bytes, const SaveOptions& options)
      : bytes_(bytes), options_(options), io_(options.io ? *options.io : default_io_) {
    result_.saved_path = path;
  }

  SaveResult run() {
    if (result_.saved_path.empty()) return fail(SaveError::Other, EINVAL, "choosing a file name");
    resolve_link();
    target_ = split(result_.saved_path);
    if (!check_target()) return std::move(result_);
    remove_stale_temps();

    TempFile temp;
    Fd fd(create_temp(temp));
    if (fd.get() < 0) return std::move(result_);
    if (old_exists_) {
      ::fchmod(fd.get(), old_mode_);  // O_CREAT's mode went through the umask
      if (::geteuid() == 0 && ::fchown(fd.get(), old_uid_, old_gid_) != 0) {
        // root saving someone's file: keeping the owner is a courtesy, not worth a failure
      }
    }
    if (!write_all(fd.get(), bytes_)) return std::move(result_);
    if (io_.fsync(fd.get()) != 0) return fail_io(errno, "flushing it to disk");
    if (old_exists_ && options_.keep_backup && !keep_backup()) return std::move(result_);
    if (io_.rename(temp.path.c_str(), target_.path.c_str()) != 0)
      return fail_io(errno, "renaming the temporary file over it");
    temp.keep();
    result_.stamp = stamp_of_fd(fd.get());
    fd.reset();
    sync_folder();  // makes the rename (and the backup link) durable
    result_.ok = true;
    return std::move(result_);
  }

 private:
  // Saving through a symbolic link replaces the file it points to, not the link.
  void resolve_link() {
    struct stat st {};
    if (::lstat(result_.saved_path.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return;
    std::error_code ec;
    const auto real = std::filesystem::canonical(result_.saved_path, ec);
    if (!ec) result_.saved_path = real.string();
  }

  bool check_target() {
    struct stat st {};
    if (::stat(target_.path.c_str(), &st) == 0) {
      if (S_ISDIR(st.st_mode)) {
        fail(SaveError::IsFolder, EISDIR, "");
        return false;
      }
      if (!S_ISREG(st.st_mode)) {
        fail(SaveError::Other, EINVAL, "checking it is a regular file");
        return false;
      }
      old_exists_ = true;
      old_mode_ = st.st_mode & 07777;
      old_uid_ = st.st_uid;
      old_gid_ = st.st_gid;
      // No write bit at all is read-only even for root, who could otherwise write anything.
      if ((old_mode_ & 0222) == 0) {
        fail(SaveError::ReadOnlyFile, EACCES, "");
        return false;
      }
      if (::access(target_.path.c_str(), W_OK) != 0) {
        const int err = errno;
        if (err == EROFS) {
          fail(SaveError::ReadOnlyDisk, err, "");
          return false;
        }
        if (err == EACCES || err == EPERM) {
          fail(SaveError::ReadOnlyFile, err, "");
          return false;
        }
      }
      return true;
    }
    const int err = errno;
    if (err != ENOENT) {
      fail(SaveError::Other, err, "looking at the file");
      return false;
    }
    struct stat dir {};
    if (::stat(target_.folder.c_str(), &dir) != 0 || !S_ISDIR(dir.st_mode)) {
      fail(SaveError::NoFolder, ENOENT, "");
      return false;
    }
    return true;
  }

  std::string temp_prefix() const { return "." + target_.name + kTempTag; }

  // A save killed half way leaves its temporary file; its process is gone, so it is ours
  // to remove. Those of a save still running in another process are left alone, unless
  // so old that the number must belong to another process by now.
  void remove_stale_temps() {
    constexpr auto kNoSaveTakesThatLong = std::chrono::minutes(10);
    DIR* dir = ::opendir(target_.folder.c_str());
    if (!dir) return;
    const std::string prefix = temp_prefix();
    const auto now = std::chrono::system_clock::now().time_since_epoch();
    while (const dirent* e = ::readdir(dir)) {
      const std::string_view name = e->d_name;
      if (!name.starts_with(prefix) || !name.ends_with(kTempSuffix)) continue;
      const long pid = std::strtol(std::string(name.substr(prefix.size())).c_str(), nullptr, 10);
      bool stale = pid <= 0 || (::kill(pid_t(pid), 0) != 0 && errno == ESRCH);
      struct stat st {};
      if (!stale && ::fstatat(::dirfd(dir), e->d_name, &st, AT_SYMLINK_NOFOLLOW) == 0)
        stale = now - std::chrono::seconds(st.st_mtim.tv_sec) > kNoSaveTakesThatLong;
      if (stale) ::unlinkat(::dirfd(dir), e->d_name, 0);
    }
    ::closedir(dir);
  }

  int create_temp(TempFile& temp) {
    static std::atomic<unsigned> counter{0};
    const auto now = std::chrono::steady_clock::now().time_since_epoch().count();
    for (int attempt = 0; attempt < 100; ++attempt) {
      const unsigned n = counter.fetch_add(1) + unsigned(now);
      const std::string path = (target_.folder == "/" ? "/" : target_.folder + "/") + temp_prefix() +
                               std::to_string(::getpid()) + "-" + std::to_string(n) + kTempSuffix;
      const mode_t mode = old_exists_ ? (old_mode_ & 0777) : 0666;
      const int fd = io_.open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, mode);
      if (fd >= 0) {
        temp.path = path;
        return fd;
      }
      const int err = errno;
      if (err == EEXIST) continue;
      if (err == EACCES || err == EPERM)
        fail(SaveError::ReadOnlyFolder, err, "");
      else if (err == EROFS)
        fail(SaveError::ReadOnlyDisk, err, "");
      else if (is_disk_full(err))
        fail(SaveError::DiskFull, err, "");
      else
        fail(SaveError::Other, err, "creating a temporary file next to it");
      return -1;
    }
    fail(SaveError::Other, EEXIST, "creating a temporary file next to it");
    return -1;
  }

  bool write_all(int fd, std::string_view bytes) {
    while (!bytes.empty()) {
      const ssize_t n = io_.write(fd, bytes.data(), bytes.size());
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        fail_io(n < 0 ? errno : EIO, "writing it");
        return false;
      }
      bytes.remove_prefix(std::size_t(n));
    }
    return true;
  }

  // NAME.bak becomes the old file: a second name for it (no copy, no space needed), or a
  // copy saved the same safe way where the file system has no hard links.
  bool keep_backup() {
    const std::string bak = backup_path_for(target_.path);
    if (::unlink(bak.c_str()) != 0 && errno != ENOENT) {
      fail(SaveError::Other, errno, "replacing the old backup " + bak);
      return false;
    }
    if (io_.link(target_.path.c_str(), bak.c_str()) == 0) {
      result_.backup_path = bak;
      return true;
    }
    const int err = errno;
    if (err != EPERM && err != ENOTSUP && err != EOPNOTSUPP && err != EMLINK && err != EXDEV) {
      fail_io(err, "keeping the previous version as " + bak);
      return false;
    }
    const ReadResult old = read_whole_file(target_.path, std::size_t(-1));
    if (!old.ok) {
      fail_io(old.error_number, "reading the previous version for " + bak);
      return false;
    }
    SaveOptions copy_options;
    copy_options.keep_backup = false;
    copy_options.io = options_.io;
    const SaveResult copy = save_file_atomically(bak, old.bytes, copy_options);
    if (!copy.ok) {
      fail_io(copy.error_number, "keeping the previous version as " + bak);
      return false;
    }
    result_.backup_path = bak;
    return true;
  }

  void sync_folder() {
    const Fd dir(::open(target_.folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
    if (dir.get() >= 0) io_.fsync(dir.get());  // the file is saved either way; some FS refuse
  }

  static FileStamp stamp_of_fd(int fd) {
    struct stat st {};
    if (::fstat(fd, &st) != 0) return {};
    FileStamp s;
    s.exists = true;
    s.device = std::uint64_t(st.st_dev);
    s.inode = std::uint64_t(st.st_ino);
    s.size_bytes = std::int64_t(st.st_size);
    s.mtime_ns = std::int64_t(st.st_mtim.tv_sec) * 1'000'000'000 + st.st_mtim.tv_nsec;
    s.ctime_ns = std::int64_t(st.st_ctim.tv_sec) * 1'000'000'000 + st.st_ctim.tv_nsec;
    return s;
  }

  SaveResult fail_io(int err, const std::string& step) {
    if (is_disk_full(err)) return fail(SaveError::DiskFull, err, step);
    if (err == EROFS) return fail(SaveError::ReadOnlyDisk, err, step);
    if (err == EACCES || err == EPERM) return fail(SaveError::ReadOnlyFolder, err, step);
    if (err == EIO) return fail(SaveError::Io, err, step);
    return fail(SaveError::Other, err, step);
  }

  SaveResult fail(SaveError kind, int err, const std::string& step) {
    const std::string& file = result_.saved_path;
    const std::string reason = std::strerror(err);
    const std::string kept =
        std::string("; your edits are kept") + (old_exists_ ? " and " + file + " is unchanged" : "");
    std::string m;
    switch (kind) {
      case SaveError::DiskFull:
        m = "disk full while saving " + file + ": " + reason + kept +
            " (free some space and save again, or use Save As)";
        break;
      case SaveError::ReadOnlyFile:
        m = "cannot save " + file + ": the file is read-only" + kept + " (make it writable, or use Save As)";
        break;
      case SaveError::ReadOnlyFolder:
        m = "cannot save " + file + ": no permission to write in the folder " + target_.folder + " (" + reason + ")" +
            kept + " (use Save As to save it elsewhere)";
        break;
      case SaveError::ReadOnlyDisk:
        m = "cannot save " + file + ": the disk is read-only (" + reason + ")" + kept +
            " (use Save As to save it elsewhere)";
        break;
      case SaveError::IsFolder:
        m = "cannot save " + file + ": it is a folder, not a file" + kept + " (use Save As)";
        break;
      case SaveError::NoFolder:
        m = "cannot save " + file + ": the folder " + target_.folder + " does not exist" + kept + " (use Save As)";
        break;
      case SaveError::Io:
        m = "cannot save " + file + ": the disk reported an error while " + step + " (" + reason + ")" + kept;
        break;
      case SaveError::Other:
      case SaveError::None:
        m = "cannot save " + file + ": " + reason + (step.empty() ? "" : " while " + step) + kept;
        break;
    }
    result_.ok = false;
    result_.error = kind;
    result_.error_number = err;
    result_.message = std::move(m);
    return result_;
  }

  std::string_view bytes_;
  const SaveOptions& options_;
  SaveIo default_io_;
  SaveIo& io_;
  SaveResult result_;
  Target target_;
  bool old_exists_ = false;
  mode_t old_mode_ = 0;
  uid_t old_uid_ = 0;
  gid_t old_gid_ = 0;
};

}  // namespace

std::string backup_path_for(const std::string& path) { return path + ".bak"; }

SaveResult save_file_atomically(const std::string& path, std::string_view bytes, const SaveOptions& options) {
  try {
    return Saver(path, bytes, options).run();
  } catch (...) {  // std::bad_alloc: nothing was renamed, the temporary file is gone
    SaveResult r;
    r.saved_path = path;
    r.error = SaveError::Other;
    r.error_number = ENOMEM;
    r.message = "cannot save " + path + ": out of memory; your edits are kept";
    return r;
  }
}

ReadResult read_whole_file(const std::string& path, std::size_t max_bytes) {
  ReadResult r;
  const auto fail = [&](int err, const std::string& why) {
    r.ok = false;
    r.bytes.clear();
    r.error_number = err;
    r.message = "cannot read " + path + ": " + why;
    return r;
  };
  const Fd fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
  if (fd.get() < 0) return fail(errno, std::strerror(errno));
  struct stat st {};
  if (::fstat(fd.get(), &st) == 0 && S_ISDIR(st.st_mode)) return fail(EISDIR, "it is a folder");
  try {
    char buf[1 << 16];
    for (;;) {
      const ssize_t n = ::read(fd.get(), buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) return fail(errno, std::strerror(errno));
      if (n == 0) break;
      if (r.bytes.size() + std::size_t(n) > max_bytes)
        return fail(EFBIG, "the file is too large (more than " + std::to_string(max_bytes) + " bytes)");
      r.bytes.append(buf, std::size_t(n));
    }
  } catch (...) {
    return fail(ENOMEM, "out of memory");
  }
  r.ok = true;
  return r;
}

}  // namespace gyropanel
