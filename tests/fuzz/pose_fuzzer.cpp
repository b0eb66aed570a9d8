// libFuzzer harness of the pose file reader: the input is a whole pose file (JSON), read for a
// 3-bone skeleton. Any Error is a normal outcome; crashes, leaks and sanitizer reports are
// findings.
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "core/io/pose_file_reader.h"

namespace {
constexpr int kBoneCount = 3;  // the seeds are 3-bone poses
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const marionette::Result<std::vector<marionette::Vec3>> pose =
      marionette::io::ParsePoseFile(text, "fuzz.pose.json", kBoneCount);
  (void)pose.ok();
  return 0;
}
