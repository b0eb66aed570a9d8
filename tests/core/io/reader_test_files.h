// Helpers for the reader tests: files written to a temporary folder, little-endian bytes.
#pragma once

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include "tests/support/test_data.h"

namespace marionette::testing {

// Writes `content` (bytes, unmodified) to <dir>/<name> and returns the path.
inline std::string WriteTestFile(const std::string& dir, const std::string& name,
                                 std::string_view content) {
  const std::string path = dir + "/" + name;
  std::ofstream out(path, std::ios::binary);
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
  return path;
}

// Appends the little-endian bytes of `value` (an arithmetic type) to *out.
template <typename T>
void AppendLittleEndian(std::string* out, T value) {
  static_assert(std::is_arithmetic_v<T>);
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if constexpr (std::endian::native == std::endian::big) {
    for (size_t k = 0; k < sizeof(T) / 2; ++k) std::swap(bytes[k], bytes[sizeof(T) - 1 - k]);
  }
  out->append(reinterpret_cast<const char*>(bytes), sizeof(T));
}

// One bad input of a reader and what its error must say.
struct BadInput {
  std::string name;      // test name suffix: letters, digits, underscores
  std::string content;   // the whole file
  std::string expected;  // a substring of the error message
};

// The test name of a BadInput parameter, for INSTANTIATE_TEST_SUITE_P.
inline std::string BadInputName(const ::testing::TestParamInfo<BadInput>& param_info) {
  return param_info.param.name;
}

}  // namespace marionette::testing
