// RigFileKindName: the words `marionette info` uses for each kind of file.
#include "core/io/rig_file.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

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

// A clip or skin is picked by index, else by name; "" is the first; anything else lists them.
TEST(ChooseByIndexOrName, PicksByIndexThenNameAndListsWhatTheFileHas) {
  const std::vector<std::string> names = {"Survey", "Walk", "2"};
  EXPECT_EQ(*ChooseByIndexOrName("clip", "", names, "Fox.glb"), 0);
  EXPECT_EQ(*ChooseByIndexOrName("clip", "1", names, "Fox.glb"), 1);
  EXPECT_EQ(*ChooseByIndexOrName("clip", "Walk", names, "Fox.glb"), 1);
  EXPECT_EQ(*ChooseByIndexOrName("clip", "2", names, "Fox.glb"), 2);
  const Result<int> missing = ChooseByIndexOrName("clip", "Jump", names, "Fox.glb");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message,
            "Fox.glb: no clip \"Jump\" (the file has: 0 \"Survey\", 1 \"Walk\", 2 \"2\")");
  EXPECT_FALSE(ChooseByIndexOrName("skin", "3", names, "Fox.glb").ok());
  EXPECT_FALSE(ChooseByIndexOrName("skin", "-1", names, "Fox.glb").ok());
  const Result<int> none = ChooseByIndexOrName("skin", "", {}, "a.glb");
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error().message, "a.glb: no skin \"\" (the file has: none)");
}

}  // namespace
}  // namespace marionette::io
