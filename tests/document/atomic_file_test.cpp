// save_file_atomically: backups, permissions and links; a child process killed at random
// moments of many saves; a full disk (a small tmpfs, and an injected ENOSPC that always
// runs); read-only folders, disks and files; the messages; stray temporary files.
#include "gyropanel/document/atomic_file.hpp"

#include <fcntl.h>
#include <grp.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "gyropanel/model/table_reader.hpp"
#include "support/temp_dir.hpp"
#include "support/test_support.hpp"

namespace gyropanel {
namespace {

namespace fs = std::filesystem;
using test::read_bytes;
using test::write_bytes;
using namespace std::chrono_literals;

std::string table(int rows, const std::string& note) {
  std::string text = "# " + note + "\nmaneuver,v_hor_kmh,v_vert_kmh,heading_deg,duration_min,note\n0,0,0,0,0,start\n";
  for (int i = 1; i < rows; ++i)
    text += std::to_string(i) + ",180,0," + std::to_string(i * 3) + ",0.5,\"" + note + ", leg " + std::to_string(i) +
            "\"\n";
  return text;
}

// Hidden temporary files of saves of `name` in `dir`.
int stray_temps(const fs::path& dir, const std::string& name) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().starts_with("." + name + ".gyropanel-")) ++n;
  return n;
}

class AtomicFile : public testing::Test {
 protected:
  void SetUp() override {
    fs::permissions(dir_, fs::perms(0755));
    path_ = (dir_ / "flight.csv").string();
  }
  test::TempDir tmp_{"atomic"};
  fs::path dir_ = tmp_.path();
  // The old file must be exactly as it was, with nothing left next to it.
  void expect_untouched(const std::string& old, const SaveResult& r) {
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(read_bytes(path_), old);
    EXPECT_EQ(stray_temps(dir_, "flight.csv"), 0);
    EXPECT_NE(r.message.find("your edits are kept"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find(path_), std::string::npos) << r.message;
  }
  std::string path_;
};

// ---------------------------------------------------------------- ordinary saves

TEST_F(AtomicFile, SavesKeepsTheOldVersionAsBackupAndThePermissions) {
  write_bytes(path_, "old\n");
  fs::permissions(path_, fs::perms(0640));
  const SaveResult r = save_file_atomically(path_, "new\n");
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.message, "");
  EXPECT_EQ(read_bytes(path_), "new\n");
  EXPECT_EQ(r.backup_path, path_ + ".bak");
  EXPECT_EQ(read_bytes(path_ + ".bak"), "old\n");
  EXPECT_EQ(fs::status(path_).permissions(), fs::perms(0640));
  EXPECT_EQ(stray_temps(dir_, "flight.csv"), 0);
  EXPECT_EQ(r.stamp, stamp_of(path_));  // what FileWatch is told is what is on disk

  ASSERT_TRUE(save_file_atomically(path_, "newer\n").ok);
  EXPECT_EQ(read_bytes(path_ + ".bak"), "new\n");  // one backup: the version before
}

TEST_F(AtomicFile, ANewFileHasNoBackup) {
  const SaveResult r = save_file_atomically(path_, "x\n");
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(read_bytes(path_), "x\n");
  EXPECT_EQ(r.backup_path, "");
  EXPECT_FALSE(fs::exists(path_ + ".bak"));
}

TEST_F(AtomicFile, BackupCanBeTurnedOff) {
  write_bytes(path_, "old\n");
  SaveOptions o;
  o.keep_backup = false;
  ASSERT_TRUE(save_file_atomically(path_, "new\n", o).ok);
  EXPECT_FALSE(fs::exists(path_ + ".bak"));
}

TEST_F(AtomicFile, SavingThroughASymbolicLinkReplacesItsTarget) {
  write_bytes(dir_ / "real.csv", "old\n");
  fs::create_symlink("real.csv", path_);
  const SaveResult r = save_file_atomically(path_, "new\n");
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_TRUE(fs::is_symlink(path_));
  EXPECT_EQ(read_bytes(dir_ / "real.csv"), "new\n");
  EXPECT_EQ(read_bytes(dir_ / "real.csv.bak"), "old\n");
}

TEST_F(AtomicFile, WithoutHardLinksTheBackupIsACopy) {
  struct NoLinks : SaveIo {
    int link(const char*, const char*) override { return errno = EPERM, -1; }
  } io;
  write_bytes(path_, "old\n");
  SaveOptions o;
  o.io = &io;
  const SaveResult r = save_file_atomically(path_, "new\n", o);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(read_bytes(path_ + ".bak"), "old\n");
  EXPECT_EQ(read_bytes(path_), "new\n");
  EXPECT_EQ(stray_temps(dir_, "flight.csv"), 0);
  EXPECT_EQ(stray_temps(dir_, "flight.csv.bak"), 0);
}

TEST_F(AtomicFile, StrayTemporaryFilesOfDeadSavesAreRemoved) {
  const pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ::waitpid(dead, nullptr, 0);
  const fs::path stale = dir_ / (".flight.csv.gyropanel-" + std::to_string(dead) + "-1.tmp");
  const fs::path running = dir_ / (".flight.csv.gyropanel-" + std::to_string(::getppid()) + "-1.tmp");
  const fs::path ancient = dir_ / (".flight.csv.gyropanel-" + std::to_string(::getppid()) + "-2.tmp");
  write_bytes(stale, "half a fi");
  write_bytes(running, "another process saving");
  write_bytes(ancient, "a number reused since");
  fs::last_write_time(ancient, fs::last_write_time(ancient) - std::chrono::hours(1));
  ASSERT_TRUE(save_file_atomically(path_, "x\n").ok);
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(running));  // its process is alive: not ours to remove
  EXPECT_FALSE(fs::exists(ancient));
}

// ---------------------------------------------------------------- kill test

// Kills the child however the test ends.
struct Child {
  pid_t pid = -1;
  ~Child() { stop(); }
  void stop() {
    if (pid > 0) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, nullptr, 0);
    }
    pid = -1;
  }
};

TEST_F(AtomicFile, KilledAtRandomMomentsLeavesTheOldOrTheNewFileWhole) {
  const std::string a = table(20, "Table A"), b = table(400, "Table B");
  const TableReadResult plan_a = read_table_text(a, "a"), plan_b = read_table_text(b, "b");
  ASSERT_TRUE(plan_a.plan && plan_b.plan);
  ASSERT_TRUE(save_file_atomically(path_, a).ok);

  // How long a save takes here, so the kills spread over every step of one.
  const auto c0 = std::chrono::steady_clock::now();
  for (int i = 0; i < 6; ++i) ASSERT_TRUE(save_file_atomically(path_, i % 2 ? a : b).ok);
  const auto per_save = (std::chrono::steady_clock::now() - c0) / 6;
  const auto max_delay_us =
      std::max<long long>(200, std::chrono::duration_cast<std::chrono::microseconds>(per_save * 2).count());

  std::mt19937 rng(42);
  // 200 rounds, or as many as fit; the deadline only guards a very slow disk.
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  int rounds = 0, seen_a = 0, seen_b = 0, mid_save = 0;
  for (; rounds < 200 && std::chrono::steady_clock::now() < deadline; ++rounds) {
    int saved[2];
    ASSERT_EQ(::pipe(saved), 0);
    Child child;
    child.pid = ::fork();
    ASSERT_GE(child.pid, 0);
    if (child.pid == 0) {
      // Round r saves (r odd ? b : a) first, then alternates; a byte after each whole save.
      for (unsigned k = unsigned(rounds);; ++k) {
        save_file_atomically(path_, k % 2 ? b : a);
        [[maybe_unused]] const ssize_t n = ::write(saved[1], "s", 1);
      }
    }
    // The delay counts from the end of the child's first save, so every round can end
    // with either table whatever the speed of the disk or of fork (slow with sanitizers):
    // odd rounds hold b, even rounds a, until the next rename lands.
    char s = 0;
    EXPECT_EQ(::read(saved[0], &s, 1), 1);
    ::close(saved[0]);
    ::close(saved[1]);
    std::this_thread::sleep_for(std::chrono::microseconds(rng() % max_delay_us));
    child.stop();

    const std::string now = read_bytes(path_);
    const bool is_a = now == a, is_b = now == b;
    EXPECT_TRUE(is_a || is_b) << "round " << rounds << ": " << now.size() << " bytes";
    seen_a += is_a;
    seen_b += is_b;
    const TableReadResult r = read_table_text(now, "now");
    ASSERT_TRUE(r.plan) << "round " << rounds;
    EXPECT_EQ(r.plan->maneuvers.size(), (is_a ? plan_a : plan_b).plan->maneuvers.size());
    if (fs::exists(path_ + ".bak")) {
      const std::string bak = read_bytes(path_ + ".bak");
      EXPECT_TRUE(bak == a || bak == b) << "round " << rounds;
    }
    const int strays = stray_temps(dir_, "flight.csv");
    EXPECT_LE(strays, 1) << "round " << rounds;  // the one being written when killed
    mid_save += strays == 1;
  }
  EXPECT_GE(rounds, 50);
  EXPECT_GT(seen_a, 0);
  EXPECT_GT(seen_b, 0);
  EXPECT_GT(mid_save, 0);  // the kills did land in the middle of saves
  RecordProperty("rounds", rounds);
  RecordProperty("killed_mid_save", mid_save);
  ASSERT_TRUE(save_file_atomically(path_, a).ok);
  EXPECT_EQ(stray_temps(dir_, "flight.csv"), 0);  // the next save cleans up
}

// ---------------------------------------------------------------- failures, injected

// Fails one system call with a chosen errno.
struct FailingIo : SaveIo {
  enum class What { Open, Write, Fsync, Rename, Link } what;
  int err;
  std::size_t written = 0;
  FailingIo(What w, int e) : what(w), err(e) {}
  int open(const char* p, int f, mode_t m) override {
    return what == What::Open ? (errno = err, -1) : SaveIo::open(p, f, m);
  }
  ssize_t write(int fd, const void* d, std::size_t n) override {
    if (what != What::Write) return SaveIo::write(fd, d, n);
    if (written == 0 && n > 1) {  // a partial write first, as a filling disk does
      const ssize_t k = SaveIo::write(fd, d, n / 2);
      written += std::size_t(k);
      return k;
    }
    return errno = err, -1;
  }
  int fsync(int fd) override { return what == What::Fsync ? (errno = err, -1) : SaveIo::fsync(fd); }
  int rename(const char* a, const char* b) override {
    return what == What::Rename ? (errno = err, -1) : SaveIo::rename(a, b);
  }
  int link(const char* a, const char* b) override {
    return what == What::Link ? (errno = err, -1) : SaveIo::link(a, b);
  }
};

SaveResult save_with(const std::string& path, const std::string& bytes, FailingIo io) {
  SaveOptions o;
  o.io = &io;
  return save_file_atomically(path, bytes, o);
}

TEST_F(AtomicFile, InjectedFullDiskKeepsTheOldFile) {
  const std::string old = table(5, "old");
  write_bytes(path_, old);
  write_bytes(path_ + ".bak", "older\n");
  const SaveResult r = save_with(path_, table(300, "new"), {FailingIo::What::Write, ENOSPC});
  expect_untouched(old, r);
  EXPECT_EQ(r.error, SaveError::DiskFull);
  EXPECT_EQ(r.error_number, ENOSPC);
  EXPECT_TRUE(
      r.message.starts_with("disk full while saving " + path_ + ": No space left on device; your edits are kept"))
      << r.message;
  EXPECT_EQ(read_bytes(path_ + ".bak"), "older\n");
  const SaveResult quota = save_with(path_, "x", {FailingIo::What::Write, EDQUOT});
  EXPECT_EQ(quota.error, SaveError::DiskFull);
  const SaveResult at_flush = save_with(path_, "x", {FailingIo::What::Fsync, ENOSPC});  // e.g. NFS
  expect_untouched(old, at_flush);
  EXPECT_EQ(at_flush.error, SaveError::DiskFull);
}

TEST_F(AtomicFile, InjectedIoErrorsKeepTheOldFile) {
  write_bytes(path_, "old\n");
  const SaveResult fsync = save_with(path_, "new\n", {FailingIo::What::Fsync, EIO});
  expect_untouched("old\n", fsync);
  EXPECT_EQ(fsync.error, SaveError::Io);
  EXPECT_NE(fsync.message.find("flushing it to disk"), std::string::npos) << fsync.message;
  const SaveResult rename = save_with(path_, "new\n", {FailingIo::What::Rename, EIO});
  expect_untouched("old\n", rename);
  const SaveResult link = save_with(path_, "new\n", {FailingIo::What::Link, EIO});
  expect_untouched("old\n", link);
  EXPECT_NE(link.message.find(".bak"), std::string::npos) << link.message;
}

TEST_F(AtomicFile, InjectedReadOnlyFolderAndDisk) {
  write_bytes(path_, "old\n");
  const SaveResult folder = save_with(path_, "new\n", {FailingIo::What::Open, EACCES});
  expect_untouched("old\n", folder);
  EXPECT_EQ(folder.error, SaveError::ReadOnlyFolder);
  EXPECT_NE(folder.message.find("no permission to write in the folder " + dir_.string()), std::string::npos)
      << folder.message;
  const SaveResult disk = save_with(path_, "new\n", {FailingIo::What::Open, EROFS});
  expect_untouched("old\n", disk);
  EXPECT_EQ(disk.error, SaveError::ReadOnlyDisk);
  EXPECT_NE(disk.message.find("the disk is read-only"), std::string::npos) << disk.message;
}

// ---------------------------------------------------------------- failures, real

TEST_F(AtomicFile, ReadOnlyFileIsRefused) {
  write_bytes(path_, "old\n");
  fs::permissions(path_, fs::perms(0444));
  const SaveResult r = save_file_atomically(path_, "new\n");
  expect_untouched("old\n", r);
  EXPECT_EQ(r.error, SaveError::ReadOnlyFile);
  EXPECT_EQ(r.message, "cannot save " + path_ + ": the file is read-only; your edits are kept and " + path_ +
                           " is unchanged (make it writable, or use Save As)");
}

TEST_F(AtomicFile, PathIsAFolderOrInAMissingFolder) {
  fs::create_directory(path_);
  const SaveResult folder = save_file_atomically(path_, "x");
  EXPECT_EQ(folder.error, SaveError::IsFolder);
  EXPECT_NE(folder.message.find("it is a folder"), std::string::npos);
  const std::string missing = (dir_ / "no-such-dir" / "f.csv").string();
  const SaveResult none = save_file_atomically(missing, "x");
  EXPECT_EQ(none.error, SaveError::NoFolder);
  EXPECT_NE(none.message.find("does not exist"), std::string::npos);
  EXPECT_FALSE(fs::exists(missing));
}

// Root writes anywhere whatever the permissions, so a read-only folder is tested as the
// user "nobody" in a child process; without root, chmod is enough.
TEST_F(AtomicFile, ReadOnlyFolderIsRefused) {
  write_bytes(path_, "old\n");
  fs::permissions(path_, fs::perms(0666));
  fs::permissions(dir_, fs::perms(0555));
  if (::geteuid() != 0) {
    const SaveResult r = save_file_atomically(path_, "new\n");
    expect_untouched("old\n", r);
    EXPECT_EQ(r.error, SaveError::ReadOnlyFolder);
    return;
  }
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::close(fds[0]);
    std::string out = "setuid failed";
    if (::setgroups(0, nullptr) == 0 && ::setgid(65534) == 0 && ::setuid(65534) == 0) {
      const SaveResult r = save_file_atomically(path_, "new\n");
      out = std::to_string(int(r.error)) + "\n" + r.message;
    }
    [[maybe_unused]] const ssize_t n = ::write(fds[1], out.data(), out.size());
    ::_exit(0);
  }
  ::close(fds[1]);
  std::string got;
  char buf[512];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;) got.append(buf, std::size_t(n));
  ::close(fds[0]);
  ::waitpid(pid, nullptr, 0);
  ASSERT_NE(got, "setuid failed");
  EXPECT_EQ(got.substr(0, got.find('\n')), std::to_string(int(SaveError::ReadOnlyFolder))) << got;
  EXPECT_NE(got.find("no permission to write in the folder " + dir_.string()), std::string::npos) << got;
  EXPECT_NE(got.find("your edits are kept"), std::string::npos) << got;
  EXPECT_EQ(read_bytes(path_), "old\n");
  EXPECT_EQ(stray_temps(dir_, "flight.csv"), 0);
}

// A tmpfs mounted for one test (root only; containers may forbid it).
struct Tmpfs {
  std::string dir, error;
  bool mounted = false;
  Tmpfs(std::string d, const char* options) : dir(std::move(d)) {
    fs::create_directories(dir);
    if (::geteuid() != 0)
      error = "needs root to mount a tmpfs";
    else if (::mount("tmpfs", dir.c_str(), "tmpfs", 0, options) != 0)
      error = std::string("mount failed: ") + std::strerror(errno);
    else
      mounted = true;
  }
  bool remount_read_only() { return ::mount("tmpfs", dir.c_str(), "tmpfs", MS_REMOUNT | MS_RDONLY, nullptr) == 0; }
  ~Tmpfs() {
    if (mounted) ::umount2(dir.c_str(), MNT_DETACH);
  }
};

TEST_F(AtomicFile, RealFullDiskOnASmallTmpfs) {
  Tmpfs disk((dir_ / "small").string(), "size=64k,mode=0755");
  if (!disk.mounted) GTEST_SKIP() << disk.error << " (the injected ENOSPC test covers this path)";
  const std::string file = disk.dir + "/flight.csv";
  const std::string old = table(10, "old");
  ASSERT_TRUE(save_file_atomically(file, old).ok);
  const std::string big = table(3000, "too big for the disk");  // ~150 KB
  const SaveResult r = save_file_atomically(file, big);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error, SaveError::DiskFull) << r.message;
  EXPECT_TRUE(r.message.starts_with("disk full while saving " + file)) << r.message;
  EXPECT_EQ(read_bytes(file), old);
  EXPECT_EQ(stray_temps(disk.dir, "flight.csv"), 0);
  EXPECT_TRUE(save_file_atomically(file, table(12, "fits")).ok);  // space came back
}

TEST_F(AtomicFile, RealReadOnlyDisk) {
  Tmpfs disk((dir_ / "ro").string(), "size=64k,mode=0755");
  if (!disk.mounted) GTEST_SKIP() << disk.error << " (the injected EROFS test covers this path)";
  const std::string file = disk.dir + "/flight.csv";
  ASSERT_TRUE(save_file_atomically(file, "old\n").ok);
  ASSERT_TRUE(disk.remount_read_only()) << std::strerror(errno);
  const SaveResult r = save_file_atomically(file, "new\n");
  EXPECT_EQ(r.error, SaveError::ReadOnlyDisk) << r.message;
  EXPECT_NE(r.message.find("the disk is read-only"), std::string::npos) << r.message;
  EXPECT_EQ(read_bytes(file), "old\n");
}

// ---------------------------------------------------------------- reading

TEST_F(AtomicFile, ReadsAWholeFileWithinItsLimitAndRefusesALargerOrMissingOne) {
  write_bytes(path_, std::string("a\0b", 3));
  const ReadResult ok = read_whole_file(path_, 100);
  ASSERT_TRUE(ok.ok);
  EXPECT_EQ(ok.bytes, std::string("a\0b", 3));
  EXPECT_FALSE(read_whole_file(path_, 2).ok);
  const ReadResult missing = read_whole_file(path_ + "x", 100);
  EXPECT_FALSE(missing.ok);
  EXPECT_EQ(missing.message, "cannot read " + path_ + "x: No such file or directory");
  EXPECT_FALSE(read_whole_file(dir_.string(), 100).ok);
}

}  // namespace
}  // namespace gyropanel
