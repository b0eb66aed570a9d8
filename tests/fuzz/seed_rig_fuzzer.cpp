// libFuzzer harness of the seed rig reader: the input is the seed rig's JSON, read as
// "<fixture folder>/fuzz.json", whose folder holds a valid "mesh.ply" and "weights.dmat"
// (fuzz_fixtures.h) for the JSON to name, so that the bone, weight and animation checks run
// on real data. Any Error is a normal outcome; crashes, leaks and sanitizer reports are findings.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/io/json_access.h"
#include "core/io/seed_rig_reader.h"
#include "tests/fuzz/fuzz_fixtures.h"

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  marionette::fuzz::FixtureFolder();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string kJsonPath = marionette::fuzz::FixtureFolder() + "/fuzz.json";
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const marionette::Result<marionette::io::JsonDocument> document =
      marionette::io::JsonDocument::Parse(text, "fuzz.json");
  if (!document.ok()) return 0;
  const marionette::Result<marionette::io::RigFile> rig =
      marionette::io::ReadSeedRig(*document, kJsonPath);
  (void)rig.ok();
  return 0;
}
