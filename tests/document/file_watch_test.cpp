// FileWatch on real files: outside changes (in place, replaced by rename, removed and
// back), our own saves ignored, touch without new bytes ignored, settling.
#include "gyropanel/document/file_watch.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "gyropanel/document/atomic_file.hpp"
#include "support/temp_dir.hpp"

namespace gyropanel {
namespace {

namespace fs = std::filesystem;

class Watch : public testing::Test {
 protected:
  void SetUp() override {
    path_ = (dir_ / "flight.csv").string();
    write("a,b\n1,2\n");
  }
  test::TempDir tmp_{"watch"};
  void write(const std::string& bytes) { std::ofstream(path_, std::ios::binary | std::ios::trunc) << bytes; }

  fs::path dir_ = tmp_.path();
  std::string path_;
};

TEST_F(Watch, NothingChangedIsNothing) {
  FileWatch w(path_, 0);
  EXPECT_EQ(w.poll(), DiskChange::None);
  EXPECT_EQ(w.poll(), DiskChange::None);
}

TEST_F(Watch, WrittenInPlaceWithTheSameSize) {
  FileWatch w(path_, 0);
  write("a,b\n3,4\n");  // same size; the modification time (nanoseconds) differs
  EXPECT_EQ(w.poll(), DiskChange::Modified);
  EXPECT_EQ(w.poll(), DiskChange::None);  // reported once
}

TEST_F(Watch, ReplacedByRenameAsSpreadsheetsSave) {
  FileWatch w(path_, 0);
  std::ofstream((dir_ / "tmp").string()) << "a,b\n1,2\n";  // same bytes, another inode...
  fs::rename(dir_ / "tmp", path_);
  EXPECT_EQ(w.poll(), DiskChange::None);  // ...is no change to reload
  std::ofstream((dir_ / "tmp").string()) << "a,b\n9,9\n";
  fs::rename(dir_ / "tmp", path_);
  EXPECT_EQ(w.poll(), DiskChange::Modified);
}

TEST_F(Watch, OurOwnSaveIsNotAChange) {
  FileWatch w(path_, 0);
  const std::string bytes = "a,b\n5,6\n";
  const SaveResult r = save_file_atomically(path_, bytes);
  ASSERT_TRUE(r.ok) << r.message;
  w.acknowledge(r.stamp, bytes);
  EXPECT_EQ(w.poll(), DiskChange::None);
  write("a,b\n7,8\n");  // then someone else
  EXPECT_EQ(w.poll(), DiskChange::Modified);
}

TEST_F(Watch, UnacknowledgedSaveIsAChange) {
  FileWatch w(path_, 0);
  ASSERT_TRUE(save_file_atomically(path_, "a,b\n5,6\n").ok);
  EXPECT_EQ(w.poll(), DiskChange::Modified);
}

TEST_F(Watch, TouchOrChmodWithoutNewBytesIsNotAChange) {
  FileWatch w(path_, 0);
  fs::last_write_time(path_, fs::last_write_time(path_) + std::chrono::seconds(5));
  ::chmod(path_.c_str(), 0600);
  EXPECT_EQ(w.poll(), DiskChange::None);
}

TEST_F(Watch, ReportsARemovedFileOnceAndItsReturnAsAChange) {
  FileWatch w(path_, 0);
  fs::remove(path_);
  EXPECT_EQ(w.poll(), DiskChange::Removed);
  EXPECT_EQ(w.poll(), DiskChange::None);
  write("a,b\n1,2\n");
  EXPECT_EQ(w.poll(), DiskChange::Modified);  // here again: reload it
}

TEST_F(Watch, AChangeIsReportedOnceItHoldsStill) {
  FileWatch w(path_, 1);
  write("a,b\n1,");  // a program half way through writing it
  EXPECT_EQ(w.poll(), DiskChange::None);
  write("a,b\n1,2,3\n");
  EXPECT_EQ(w.poll(), DiskChange::None);  // still changing
  EXPECT_EQ(w.poll(), DiskChange::Modified);
  EXPECT_EQ(w.poll(), DiskChange::None);
}

TEST_F(Watch, AcknowledgeDiskAfterReload) {
  FileWatch w(path_, 0);
  write("a,b\n3,4\n");
  w.acknowledge_disk();  // reloaded (or the instructor chose to keep the edits)
  EXPECT_EQ(w.poll(), DiskChange::None);
}

TEST_F(Watch, NotWatchingIsNothing) {
  FileWatch w;
  EXPECT_EQ(w.poll(), DiskChange::None);
  FileWatch v(path_, 0);
  v.stop();
  write("x");
  EXPECT_EQ(v.poll(), DiskChange::None);
}

TEST(FileStampTest, OfAMissingFile) {
  EXPECT_FALSE(stamp_of("/no/such/file").exists);
  EXPECT_FALSE(stamp_of("").exists);
  EXPECT_EQ(content_hash("abc"), content_hash("abc"));
  EXPECT_NE(content_hash("abc"), content_hash("abd"));
}

}  // namespace
}  // namespace gyropanel
