// libFuzzer harness of the BVH reader: the input is a whole .bvh file, parsed (ParseBvh) and,
// when valid, turned into a rig and clip (BvhRig). Any Error is a normal outcome; crashes,
// leaks and sanitizer reports are findings.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/io/bvh_reader.h"
#include "core/io/bvh_rig.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const marionette::Result<marionette::io::BvhFile> bvh =
      marionette::io::ParseBvh(text, "fuzz.bvh");
  if (!bvh.ok()) return 0;
  const marionette::Result<marionette::io::RigFile> rig = marionette::io::BvhRig(*bvh, "fuzz.bvh");
  (void)rig.ok();
  return 0;
}
