#include "core/io/zip_writer.h"

#include <gtest/gtest.h>

#include <cstdint>

#include "core/base/crc32.h"

namespace marionette::io {
namespace {

std::uint32_t Read32(const std::string& s, size_t at) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i)
    v = v << 8 | static_cast<unsigned char>(s[at + static_cast<size_t>(i)]);
  return v;
}

std::uint32_t Read16(const std::string& s, size_t at) {
  return static_cast<unsigned char>(s[at]) | static_cast<unsigned char>(s[at + 1]) << 8;
}

// Walks the archive as an unzip tool does: the end record gives the central directory, whose
// entries give each member's local header; names, sizes, CRC-32s and data are what went in.
TEST(ZipWriter, StoredMembersCanBeFoundFromTheEndRecord) {
  const std::vector<ZipMember> members = {
      {"a.npy", "hello"}, {"dir/b.json", std::string(300, 'z')}, {"empty", ""}};
  Result<std::string> zip = WriteZipStored(members);
  ASSERT_TRUE(zip.ok());
  const std::string& z = *zip;
  const size_t end = z.size() - 22;
  ASSERT_EQ(Read32(z, end), 0x06054b50u);
  EXPECT_EQ(Read16(z, end + 10), 3u);
  size_t entry = Read32(z, end + 16);
  for (const ZipMember& m : members) {
    ASSERT_EQ(Read32(z, entry), 0x02014b50u);
    EXPECT_EQ(Read16(z, entry + 10), 0u);  // stored
    EXPECT_EQ(Read32(z, entry + 16), Crc32(m.data));
    EXPECT_EQ(Read32(z, entry + 20), m.data.size());
    const size_t name_length = Read16(z, entry + 28);
    EXPECT_EQ(z.substr(entry + 46, name_length), m.name);
    const size_t local = Read32(z, entry + 42);
    ASSERT_EQ(Read32(z, local), 0x04034b50u);
    EXPECT_EQ(Read32(z, local + 14), Crc32(m.data));
    const size_t data = local + 30 + Read16(z, local + 26) + Read16(z, local + 28);
    EXPECT_EQ(z.substr(data, m.data.size()), m.data);
    entry += 46 + name_length;
  }
  EXPECT_EQ(entry, end);
}

}  // namespace
}  // namespace marionette::io
