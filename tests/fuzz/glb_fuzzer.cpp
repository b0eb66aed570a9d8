// libFuzzer harness of the glTF reader for binary glTF: the input is a whole .glb file, read as
// "<fixture folder>/fuzz.glb" (ParseGltf), whose folder holds "buffer.bin" (64 bytes) for an
// external buffer to name. Any Error is a normal outcome; crashes, leaks and sanitizer reports
// are findings.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/io/gltf_reader.h"
#include "tests/fuzz/fuzz_fixtures.h"

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  marionette::fuzz::FixtureFolder();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string kPath = marionette::fuzz::FixtureFolder() + "/fuzz.glb";
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const marionette::Result<marionette::io::GltfScene> scene =
      marionette::io::ParseGltf(bytes, kPath);
  (void)scene.ok();
  return 0;
}
