// libFuzzer harness of the PLY reader (binary little-endian and ASCII): the input is a whole
// .ply file. Any Error is a normal outcome; crashes, leaks and sanitizer reports are findings.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/io/ply_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const marionette::Result<marionette::rig::Mesh> mesh =
      marionette::io::ParsePly(bytes, "fuzz.ply");
  (void)mesh.ok();
  return 0;
}
