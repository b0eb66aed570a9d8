// A corpus file that a reader must refuse, with the whole message it must give: the parameter
// of the table-driven bad-file tests (tests/data/<format>/).
#pragma once

#include <gtest/gtest.h>

#include <ostream>
#include <string>

namespace marionette::testing {

struct BadFile {
  std::string file;      // in the corpus folder
  std::string expected;  // the whole message
};

inline void PrintTo(const BadFile& bad, std::ostream* out) { *out << bad.file; }

// The test name of a case: its file name with '.' as '_'.
inline std::string BadFileName(const ::testing::TestParamInfo<BadFile>& info) {
  std::string name = info.param.file;
  for (char& c : name) {
    if (c == '.') c = '_';
  }
  return name;
}

}  // namespace marionette::testing
