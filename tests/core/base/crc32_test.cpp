#include "core/base/crc32.h"

#include <gtest/gtest.h>

namespace marionette {
namespace {

// The standard check value of CRC-32/ISO-HDLC, and two more from zip tools.
TEST(Crc32, GivesTheStandardCheckValues) {
  EXPECT_EQ(Crc32("123456789"), 0xCBF43926u);
  EXPECT_EQ(Crc32(""), 0u);
  EXPECT_EQ(Crc32("a"), 0xE8B7BE43u);
  EXPECT_EQ(Crc32(std::string_view("\0\0\0\0", 4)), 0x2144DF1Cu);
}

}  // namespace
}  // namespace marionette
