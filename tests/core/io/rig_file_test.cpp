// RigFileKindName: the words `marionette info` uses for each kind of file.
#include "core/io/rig_file.h"

#include <gtest/gtest.h>

namespace marionette::io {
namespace {

TEST(RigFile, EachKindHasItsName) {
  EXPECT_EQ(RigFileKindName(RigFileKind::kSeedRig), "seed rig");
  EXPECT_EQ(RigFileKindName(RigFileKind::kBvhMotion), "BVH motion");
  EXPECT_EQ(RigFileKindName(RigFileKind::kGltf), "glTF rig");
  EXPECT_EQ(RigFileKindName(RigFileKind::kKeyframeFile), "keyframe file");
  const RigFile file;
  EXPECT_EQ(file.kind, RigFileKind::kSeedRig);
  EXPECT_FALSE(file.range.has_value());
}

}  // namespace
}  // namespace marionette::io
