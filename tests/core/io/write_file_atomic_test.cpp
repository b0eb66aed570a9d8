#include "core/io/write_file_atomic.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/support/test_data.h"

namespace marionette::io {
namespace {

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(WriteFileAtomic, ReplacesTheFileAndLeavesNoTemporary) {
  const std::string dir = testing::MakeTempDir("atomic");
  const std::string path = dir + "/out.json";
  ASSERT_TRUE(WriteFileAtomic(path, "first").ok());
  ASSERT_TRUE(WriteFileAtomic(path, "second\n").ok());
  EXPECT_EQ(Slurp(path), "second\n");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1);
}

TEST(WriteFileAtomic, FailureInAMissingFolderSaysWhy) {
  const Status status = WriteFileAtomic("/nonexistent-folder/out.json", "x");
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("out.json: cannot create a file in /nonexistent-folder"),
            std::string::npos)
      << status.error().message;
}

TEST(WriteFileAtomic, FailureInAReadOnlyFolderKeepsTheOldFile) {
  if (geteuid() == 0) {
    // root ignores folder permissions; a path under a regular file cannot be created by anyone.
    const std::string dir = testing::MakeTempDir("atomic");
    std::ofstream(dir + "/file") << "old";
    EXPECT_FALSE(WriteFileAtomic(dir + "/file/out.json", "new").ok());
    EXPECT_EQ(Slurp(dir + "/file"), "old");
    return;
  }
  const std::string dir = testing::MakeTempDir("atomic");
  const std::string path = dir + "/out.json";
  ASSERT_TRUE(WriteFileAtomic(path, "old").ok());
  ASSERT_EQ(chmod(dir.c_str(), 0555), 0);
  const Status status = WriteFileAtomic(path, "new");
  chmod(dir.c_str(), 0755);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("Permission denied"), std::string::npos);
  EXPECT_EQ(Slurp(path), "old");
}

TEST(WriteFileAtomic, FailureMidwayKeepsTheOldFileAndLeavesNoTemporary) {
  const std::string dir = testing::MakeTempDir("atomic");
  const std::string path = dir + "/out.json";
  ASSERT_TRUE(WriteFileAtomic(path, "old contents").ok());
  ASSERT_EQ(setenv("MARIONETTE_FAIL_WRITE_AFTER_BYTES", "4", 1), 0);
  const Status status = WriteFileAtomic(path, "new contents, longer than four bytes");
  unsetenv("MARIONETTE_FAIL_WRITE_AFTER_BYTES");
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().message, "out.json: write failed: No space left on device");
  EXPECT_EQ(Slurp(path), "old contents");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1);
}

TEST(WriteFileAtomic, TemporariesOfKilledWritersAreRemovedAndLiveOnesKept) {
  const std::string dir = testing::MakeTempDir("atomic");
  const std::string path = dir + "/out.json";
  const pid_t child = fork();  // a process id that has gone once the child is reaped
  if (child == 0) _exit(0);
  ASSERT_GT(child, 0);
  waitpid(child, nullptr, 0);
  const std::string stale = dir + "/.out.json.tmp-" + std::to_string(child) + "-a1b2c3";
  const std::string live = dir + "/.out.json.tmp-" + std::to_string(getpid()) + "-d4e5f6";
  const std::string other = dir + "/.other.json.tmp-" + std::to_string(child) + "-g7h8i9";
  const std::string odd = dir + "/.out.json.tmp-XYZ";
  for (const std::string& file : {stale, live, other, odd}) std::ofstream(file) << "partial";
  EXPECT_EQ(RemoveStaleTemporaries(path), 1);
  EXPECT_FALSE(std::filesystem::exists(stale));
  EXPECT_TRUE(std::filesystem::exists(live));   // a write may be in progress
  EXPECT_TRUE(std::filesystem::exists(other));  // another file's
  EXPECT_TRUE(std::filesystem::exists(odd));    // not one of ours
  std::ofstream(stale) << "partial";
  ASSERT_TRUE(WriteFileAtomic(path, "new").ok());  // a write cleans up first
  EXPECT_FALSE(std::filesystem::exists(stale));
  EXPECT_EQ(Slurp(path), "new");
}

}  // namespace
}  // namespace marionette::io
