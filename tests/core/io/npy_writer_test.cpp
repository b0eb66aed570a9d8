#include "core/io/npy_writer.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace marionette::io {
namespace {

// The header's dict text after the 10-byte preamble, without its padding.
std::string HeaderText(const std::string& npy) {
  const size_t length = static_cast<unsigned char>(npy[8]) | static_cast<unsigned char>(npy[9])
                                                                 << 8;
  std::string text = npy.substr(10, length);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\n')) text.pop_back();
  return text;
}

TEST(NpyWriter, WritesTheVersionOneHeaderPaddedTo64Bytes) {
  const std::vector<std::int64_t> shape = {2, 3};
  const std::string data(6 * 8, 'x');
  const std::string npy = WriteNpy("<f8", shape, data);
  EXPECT_EQ(npy.substr(0, 8), std::string("\x93NUMPY\x01\x00", 8));
  const size_t length = static_cast<unsigned char>(npy[8]) | static_cast<unsigned char>(npy[9])
                                                                 << 8;
  EXPECT_EQ((10 + length) % 64, 0u);
  EXPECT_EQ(npy[10 + length - 1], '\n');
  EXPECT_EQ(HeaderText(npy), "{'descr': '<f8', 'fortran_order': False, 'shape': (2, 3), }");
  EXPECT_EQ(npy.substr(10 + length), data);
}

// A one-dimensional shape keeps Python's trailing comma; a scalar has the empty tuple.
TEST(NpyWriter, WritesOneDimensionalAndScalarShapesAsPythonTuples) {
  const std::vector<std::int64_t> one = {5};
  EXPECT_EQ(HeaderText(WriteNpy("<f4", one, std::string(20, '\0'))),
            "{'descr': '<f4', 'fortran_order': False, 'shape': (5,), }");
  EXPECT_EQ(HeaderText(WriteNpy("<f4", {}, std::string(4, '\0'))),
            "{'descr': '<f4', 'fortran_order': False, 'shape': (), }");
}

}  // namespace
}  // namespace marionette::io
