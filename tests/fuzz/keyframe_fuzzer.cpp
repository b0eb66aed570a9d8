// libFuzzer harness of the keyframe file reader: the input is a whole keyframe file, parsed and
// matched by bone name to a fixed 22-bone humanoid (ReadKeyframeText), and also through the
// two-step path the editor uses (KeyframeJsonFrom, then MatchKeyframeJson). Any Error is a
// normal outcome; crashes, leaks and sanitizer reports are findings.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>

#include "core/io/json_access.h"
#include "core/io/keyframe_file.h"
#include "tests/fuzz/fuzz_fixtures.h"
#include "tests/support/rig_builders.h"

namespace {

const marionette::rig::Skeleton& Humanoid() {
  static const marionette::rig::Skeleton skeleton = marionette::testing::MakeTPoseHumanoid();
  return skeleton;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  marionette::fuzz::FixtureFolder();
  Humanoid();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace io = marionette::io;
  static const std::string kPath = marionette::fuzz::FixtureFolder() + "/walk.keys.json";
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const marionette::Result<io::KeyframeLoad> load =
      io::ReadKeyframeText(text, "walk.keys.json", Humanoid());
  (void)load.ok();
  marionette::Result<io::JsonDocument> json = io::JsonDocument::Parse(text, "walk.keys.json");
  if (!json.ok()) return 0;
  const marionette::Result<io::KeyframeJson> keys =
      io::KeyframeJsonFrom(std::move(json).value(), kPath);
  if (!keys.ok()) return 0;
  const marionette::Result<io::KeyframeLoad> matched = io::MatchKeyframeJson(*keys, Humanoid());
  (void)matched.ok();
  return 0;
}
