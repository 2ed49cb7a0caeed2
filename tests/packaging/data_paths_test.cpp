// The bundled data's folder found from the program's location (model/data_paths.hpp): a build
// folder, an install, a moved install, the environment's override, and lessons by name.
#include "gyropanel/model/data_paths.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "support/scoped_env.hpp"
#include "support/temp_dir.hpp"

namespace gyropanel {
namespace {

namespace fs = std::filesystem;
using test::ScopedEnv;
using test::TempDir;

void make_file(const fs::path& path) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << "x\n";
}

TEST(DataDir, AnInstallFindsShareBesideBin) {
  TempDir t("datadir");
  fs::create_directories(t.path() / "prefix" / "share" / "gyropanel");
  const auto dir = data_dir_for(t.path() / "prefix" / "bin" / "gyropanel", "");
  ASSERT_TRUE(dir);
  EXPECT_EQ(*dir, (t.path() / "prefix" / "share" / "gyropanel").lexically_normal());
}

TEST(DataDir, AMovedInstallFindsItsOwnShareNotTheOld) {
  TempDir t("datadir");
  fs::create_directories(t.path() / "old" / "share" / "gyropanel");
  fs::create_directories(t.path() / "new" / "share" / "gyropanel");
  const auto dir = data_dir_for(t.path() / "new" / "bin" / "gyropanel", "");
  ASSERT_TRUE(dir);
  EXPECT_EQ(*dir, (t.path() / "new" / "share" / "gyropanel").lexically_normal());
}

TEST(DataDir, ABuildFolderFindsShareBesideTheProgram) {
  TempDir t("datadir");
  fs::create_directories(t.path() / "build" / "share" / "gyropanel");
  fs::create_directories(t.path() / "share" / "gyropanel");
  const auto dir = data_dir_for(t.path() / "build" / "gyropanel", "");
  ASSERT_TRUE(dir);
  EXPECT_EQ(*dir, (t.path() / "build" / "share" / "gyropanel").lexically_normal());
}

TEST(DataDir, TheEnvironmentComesFirstWhenItsFolderExists) {
  TempDir t("datadir");
  fs::create_directories(t.path() / "prefix" / "share" / "gyropanel");
  fs::create_directories(t.path() / "mine");
  const auto dir = data_dir_for(t.path() / "prefix" / "bin" / "gyropanel", (t.path() / "mine").string());
  ASSERT_TRUE(dir);
  EXPECT_EQ(*dir, t.path() / "mine");
  const auto missing = data_dir_for(t.path() / "prefix" / "bin" / "gyropanel", (t.path() / "none").string());
  ASSERT_TRUE(missing);
  EXPECT_EQ(*missing, (t.path() / "prefix" / "share" / "gyropanel").lexically_normal());
}

TEST(DataDir, NothingWhenNoFolderExists) {
  TempDir t("datadir");
  EXPECT_FALSE(data_dir_for(t.path() / "bin" / "gyropanel", ""));
}

TEST(BundledLesson, FoundByNameWithOrWithoutItsExtension) {
  TempDir t("datadir");
  make_file(t.path() / "lessons" / "static-blockage.toml");
  ScopedEnv env("GYROPANEL_DATA_DIR", t.path().string());
  const auto by_name = bundled_lesson("static-blockage");
  ASSERT_TRUE(by_name);
  EXPECT_EQ(*by_name, t.path() / "lessons" / "static-blockage.toml");
  EXPECT_EQ(bundled_lesson("static-blockage.toml"), by_name);
}

TEST(BundledLesson, NotForPathsMissingFilesOrFolders) {
  TempDir t("datadir");
  make_file(t.path() / "lessons" / "static-blockage.toml");
  fs::create_directories(t.path() / "lessons" / "folder.toml");
  ScopedEnv env("GYROPANEL_DATA_DIR", t.path().string());
  EXPECT_FALSE(bundled_lesson("lessons/static-blockage"));
  EXPECT_FALSE(bundled_lesson("../lessons/static-blockage"));
  EXPECT_FALSE(bundled_lesson("no-such-lesson"));
  EXPECT_FALSE(bundled_lesson("folder"));
  EXPECT_FALSE(bundled_lesson(""));
}

}  // namespace
}  // namespace gyropanel
