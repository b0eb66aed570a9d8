// Where tests find data: the shared rigs and glTF samples (../shared/data), the repository.
#pragma once

#include <string>

namespace marionette::testing {

// Absolute path of ../shared/data/<relative>; "" when the shared data folder is absent.
std::string SharedDataPath(const std::string& relative);

// True when ../shared/data/<relative> exists.
bool HasSharedData(const std::string& relative);

// A fresh empty folder under the system temporary directory, unique per call.
std::string MakeTempDir(const std::string& prefix);

}  // namespace marionette::testing

// Skips the current test with a clear message when a shared data file is absent.
#define MARIONETTE_REQUIRE_SHARED_DATA(relative)                                          \
  do {                                                                                    \
    if (!::marionette::testing::HasSharedData(relative)) {                                \
      GTEST_SKIP() << "shared data " << (relative) << " not found under ../shared/data; " \
                   << "this test needs the project's shared rigs";                        \
    }                                                                                     \
  } while (0)
