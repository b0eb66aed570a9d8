// ReadFileBytes: the whole file, unmodified, or an error naming it.
#include "core/io/read_file_bytes.h"

#include <gtest/gtest.h>

#include <fstream>

#include "tests/support/test_data.h"

namespace marionette::io {
namespace {

TEST(ReadFileBytes, ReadsEveryByteAsWritten) {
  const std::string dir = testing::MakeTempDir("bytes");
  const std::string bytes("a\0b\r\nc\xff", 7);
  std::ofstream(dir + "/x.bin", std::ios::binary) << bytes;
  const Result<std::string> read = ReadFileBytes(dir + "/x.bin");
  ASSERT_TRUE(read.ok()) << read.error().message;
  EXPECT_EQ(*read, bytes);
}

TEST(ReadFileBytes, AMissingFileOrAFolderIsAnErrorNamingIt) {
  const std::string dir = testing::MakeTempDir("bytes");
  const Result<std::string> missing = ReadFileBytes(dir + "/absent.ply");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message.rfind("absent.ply", 0), 0u) << missing.error().message;
  EXPECT_FALSE(ReadFileBytes(dir).ok());
}

}  // namespace
}  // namespace marionette::io
