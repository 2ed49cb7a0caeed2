// RecoveryStore: a session killed after writing its edits is found by the next start with
// the exact text; running sessions, saved and stale files are not offered; throttling.
#include "gyropanel/document/recovery.hpp"

#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "gyropanel/document/atomic_file.hpp"
#include "support/temp_dir.hpp"
#include "support/test_support.hpp"

namespace gyropanel {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using Clock = RecoveryStore::Clock;

constexpr const char* kEdited =
    "\xEF\xBB\xBF# unsaved edits\r\n"
    "maneuver,v_hor_kmh,v_vert_kmh,heading_deg,duration_min,note\r\n"
    "0,0,0,0,0,\"Start, \"\"ramp\"\"\"\r\n"
    "1,100,0,0,2.50,edited\r\n";

class Recovery : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = (base_ / "state" / "gyropanel" / "recovery").string();
    flight_ = (base_ / "flight.csv").string();
    ASSERT_TRUE(save_file_atomically(flight_, "v_hor_kmh,v_vert_kmh,heading_deg,duration_min\n0,0,0,0\n1,0,0,1\n").ok);
  }

  // A document with unsaved edits of flight_.
  TableDocument edited() const { return TableDocument::from_text(kEdited, flight_); }

  test::TempDir tmp_{"recovery"};
  fs::path base_ = tmp_.path();
  std::string dir_, flight_;
};

TEST_F(Recovery, KilledSessionIsFoundWithTheExactText) {
  const char c = test::run_in_child_then_kill(
      [&](const test::CrashHere& crash_here) {
        RecoveryStore store(dir_);
        crash_here(store.maybe_write(Clock::now(), edited(), true) ? 'w' : 'f');
      },
      [&] {
        const RecoveryStore other(dir_);  // a second instance while that one runs: not offered
        EXPECT_TRUE(other.find_recoverable().empty());
      });
  ASSERT_EQ(c, 'w');

  const RecoveryStore next(dir_);  // the next start
  const std::vector<RecoveryEntry> found = next.find_recoverable();
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].text, kEdited);
  EXPECT_EQ(found[0].document_path, flight_);
  EXPECT_GT(found[0].written_unix_ns, 0);
  const TableDocument restored = TableDocument::from_text(found[0].text, found[0].document_path);
  EXPECT_EQ(restored.serialize(), kEdited);
  EXPECT_EQ(restored.cell_text(1, 5), "edited");

  EXPECT_TRUE(RecoveryStore::remove(found[0]));
  EXPECT_TRUE(next.find_recoverable().empty());
}

TEST_F(Recovery, RunningSessionInThisProcessIsNotOffered) {
  RecoveryStore running(dir_);
  ASSERT_TRUE(running.maybe_write(Clock::now(), edited(), true)) << running.last_error();
  EXPECT_TRUE(fs::exists(running.session_file()));
  const RecoveryStore other(dir_);
  EXPECT_TRUE(other.find_recoverable().empty());
}

TEST_F(Recovery, WritesAreThrottledAndOnlyWhenTheTextChanged) {
  RecoveryStore store(dir_, 3s);
  TableDocument doc = edited();
  const auto t0 = Clock::now();
  EXPECT_TRUE(store.maybe_write(t0, doc, true));  // the first at once
  ASSERT_FALSE(doc.set_cell(1, 5, "more").empty());
  EXPECT_FALSE(store.maybe_write(t0 + 1s, doc, true));
  EXPECT_FALSE(store.maybe_write(t0 + 2900ms, doc, true));
  EXPECT_TRUE(store.maybe_write(t0 + 3s, doc, true));
  EXPECT_FALSE(store.maybe_write(t0 + 10s, doc, true));  // nothing new
  const ReadResult on_disk = read_whole_file(store.session_file(), 1 << 20);
  ASSERT_TRUE(on_disk.ok);
  EXPECT_NE(on_disk.bytes.find("1,100,0,0,2.50,more\r\n"), std::string::npos);
  EXPECT_TRUE(store.write_now(doc));
}

TEST_F(Recovery, SavedOrCleanDocumentsLeaveNothing) {
  {
    RecoveryStore store(dir_);
    ASSERT_TRUE(store.maybe_write(Clock::now(), edited(), true));
    EXPECT_FALSE(store.maybe_write(Clock::now(), edited(), false));  // undone back to saved
    EXPECT_FALSE(fs::exists(store.session_file()));
    ASSERT_TRUE(store.maybe_write(Clock::now(), edited(), true));
    store.discard();  // saved, or a clean exit
  }
  {
    const RecoveryStore next(dir_);
    EXPECT_TRUE(next.find_recoverable().empty());
  }
  for (const auto& e : fs::directory_iterator(dir_)) ADD_FAILURE() << "left behind: " << e.path();
}

// The file's time set on the clock of the recovery's "written" line (file times may be
// coarser than that clock, so no waiting orders them).
void set_file_time(const std::string& path, std::int64_t unix_ns) {
  const std::chrono::sys_time<std::chrono::nanoseconds> at{std::chrono::nanoseconds(unix_ns)};
  fs::last_write_time(path, std::chrono::file_clock::from_sys(at));
}

TEST_F(Recovery, EditsOlderThanTheFileOnDiskAreNotOffered) {
  {
    RecoveryStore gone(dir_);
    ASSERT_TRUE(gone.write_now(edited()));
  }  // ended without discard
  std::int64_t written_ns = 0;
  {
    const RecoveryStore next(dir_);
    const std::vector<RecoveryEntry> found = next.find_recoverable();
    ASSERT_EQ(found.size(), 1u);
    written_ns = found[0].written_unix_ns;
  }
  ASSERT_TRUE(save_file_atomically(flight_, "v_hor_kmh,v_vert_kmh,heading_deg,duration_min\n0,0,0,0\n2,0,0,1\n").ok);
  set_file_time(flight_, written_ns - 1'000'000'000);  // a file older than the edits: they are offered
  EXPECT_EQ(RecoveryStore(dir_).find_recoverable().size(), 1u);
  set_file_time(flight_, written_ns + 1'000'000'000);  // saved a second after them
  const RecoveryStore later(dir_);
  EXPECT_TRUE(later.find_recoverable().empty());      // saved (e.g. from a spreadsheet) since
  for (const auto& e : fs::directory_iterator(dir_))  // and of no use: removed
    EXPECT_NE(e.path().extension(), ".recovery") << e.path();
}

TEST_F(Recovery, IdenticalToTheFileOnDiskIsNotOffered) {
  const ReadResult disk = read_whole_file(flight_, 1 << 20);
  {
    RecoveryStore gone(dir_);
    ASSERT_TRUE(gone.write_now(TableDocument::from_text(disk.bytes, flight_)));
  }
  const RecoveryStore next(dir_);
  EXPECT_TRUE(next.find_recoverable().empty());
  for (const auto& e : fs::directory_iterator(dir_)) EXPECT_NE(e.path().extension(), ".recovery") << e.path();
}

TEST_F(Recovery, LocksOfDeadSessionsWithNothingToRecoverAreRemoved) {
  const char c = test::run_in_child_then_kill([&](const test::CrashHere& crash_here) {
    RecoveryStore store(dir_);  // no edits: only its lock file, which the crash leaves
    crash_here('s');
  });
  ASSERT_EQ(c, 's');
  std::vector<fs::path> dead;
  for (const auto& e : fs::directory_iterator(dir_)) dead.push_back(e.path());
  ASSERT_EQ(dead.size(), 1u);
  ASSERT_EQ(dead[0].extension(), ".lock");

  const fs::path starting = fs::path(dir_) / "12345-6.lock";  // created, not yet locked
  std::ofstream(starting.string()) << "";
  RecoveryStore running(dir_);  // ours, held
  {
    const RecoveryStore next(dir_);
    (void)next.find_recoverable();
  }
  EXPECT_TRUE(fs::exists(dead[0]));  // young: it could be a session starting
  fs::last_write_time(dead[0], fs::last_write_time(dead[0]) - std::chrono::minutes(2));
  fs::last_write_time(starting, fs::last_write_time(starting) - std::chrono::seconds(10));
  {
    const RecoveryStore next(dir_);
    EXPECT_TRUE(next.find_recoverable().empty());
  }
  EXPECT_FALSE(fs::exists(dead[0]));
  EXPECT_TRUE(fs::exists(starting));
  int running_locks = 0;
  for (const auto& e : fs::directory_iterator(dir_)) running_locks += e.path() != starting;
  EXPECT_EQ(running_locks, 1);  // the running session's lock stays
}

TEST_F(Recovery, ANewFlightNeverSavedIsOffered) {
  {
    RecoveryStore gone(dir_);
    ASSERT_TRUE(gone.write_now(TableDocument::new_from_template()));
  }
  const RecoveryStore next(dir_);
  const auto found = next.find_recoverable();
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].document_path, "");
  EXPECT_EQ(found[0].text, TableDocument::new_from_template().serialize());
}

TEST_F(Recovery, DamagedFilesAreIgnored) {
  fs::create_directories(dir_);
  std::ofstream(dir_ + "/junk.recovery") << "not a recovery file";
  std::ofstream(dir_ + "/cut.recovery") << "gyropanel recovery 1\npath 0\n\nwritten_unix_ns 5\ntext 100\nshort";
  const RecoveryStore next(dir_);
  EXPECT_TRUE(next.find_recoverable().empty());
}

TEST(RecoveryDir, IsUnderXdgStateHomeElseUnderHome) {
  const char* old_state = std::getenv("XDG_STATE_HOME");
  const char* old_home = std::getenv("HOME");
  const std::string saved_state = old_state ? old_state : "", saved_home = old_home ? old_home : "";
  ::setenv("XDG_STATE_HOME", "/x/state", 1);
  EXPECT_EQ(RecoveryStore::default_dir(), "/x/state/gyropanel/recovery");
  ::setenv("XDG_STATE_HOME", "relative", 1);  // the spec says to ignore relative paths
  ::setenv("HOME", "/home/i", 1);
  EXPECT_EQ(RecoveryStore::default_dir(), "/home/i/.local/state/gyropanel/recovery");
  if (old_state)
    ::setenv("XDG_STATE_HOME", saved_state.c_str(), 1);
  else
    ::unsetenv("XDG_STATE_HOME");
  if (old_home)
    ::setenv("HOME", saved_home.c_str(), 1);
  else
    ::unsetenv("HOME");
}

}  // namespace
}  // namespace gyropanel
