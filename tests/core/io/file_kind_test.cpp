#include "core/io/file_kind.h"

#include <gtest/gtest.h>

namespace marionette::io {
namespace {

TEST(FileKind, RecognisesExtensionsInAnyCase) {
  EXPECT_TRUE(IsGltfPath("a/RiggedSimple.gltf"));
  EXPECT_TRUE(IsGltfPath("Fox.GLB"));
  EXPECT_FALSE(IsGltfPath("arm.json"));
  EXPECT_FALSE(IsGltfPath("gltf"));
  EXPECT_TRUE(IsBvhPath("walk.BVH"));
  EXPECT_TRUE(IsBvhPath("/a/b/run.bvh"));
  EXPECT_FALSE(IsBvhPath("bvh"));
  EXPECT_FALSE(IsBvhPath("walk.bvh.json"));
}

}  // namespace
}  // namespace marionette::io
