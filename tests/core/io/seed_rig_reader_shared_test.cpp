// The seed rigs of ../shared/data/seed-rigs read end to end (skipped when the data is absent).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/io/seed_rig_reader.h"
#include "tests/support/test_data.h"

namespace marionette::io {
namespace {

// Every vertex has one influence of weight 1 (the seed rigs are rigid).
void ExpectRigidWeights(const rig::Rig& rig) {
  ASSERT_TRUE(rig.has_weights());
  ASSERT_EQ(rig.weights.vertex_count(), rig.mesh.vertex_count());
  ASSERT_EQ(rig.weights.max_influences(), 1);
  for (int v = 0; v < rig.weights.vertex_count(); ++v) {
    ASSERT_EQ(rig.weights.weights(v)[0], 1.0) << "vertex " << v;
    const int bone = rig.weights.bones(v)[0];
    ASSERT_GE(bone, 0);
    ASSERT_LT(bone, rig.skeleton.size());
    ASSERT_GE(rig.skeleton.bone(bone).weight_column, 0) << "vertex " << v;
  }
}

Result<RigFile> ReadShared(const std::string& name) {
  return ReadSeedRig(testing::SharedDataPath("seed-rigs/" + name));
}

TEST(SeedRigReaderShared, RobotArm) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/robot-arm.json");
  const Result<RigFile> seed = ReadShared("robot-arm.json");
  ASSERT_TRUE(seed.ok()) << seed.error().message;
  const rig::Rig& rig = seed->rig;
  EXPECT_EQ(rig.name, "robot-arm");
  ASSERT_EQ(rig.skeleton.size(), 7);
  EXPECT_EQ(rig.skeleton.bone(0).name, "bone_0");
  EXPECT_EQ(rig.skeleton.bone(6).name, "bone_6");
  EXPECT_EQ(rig.skeleton.bone(3).parent, 2);
  EXPECT_EQ(rig.skeleton.bone(3).length, 0.161533);
  EXPECT_EQ(rig.skeleton.bone(3).xzx_min, Vec3(0, -60, 0));
  EXPECT_EQ(rig.skeleton.bone(6).xzx_max, Vec3(0, 0, 1e10));
  EXPECT_EQ(rig.skeleton.bone(2).rest_T.translation(), Vec3(2.5362435210341683E-18, 0.04142, 0));
  EXPECT_EQ(rig.mesh.vertex_count(), 4646);
  EXPECT_EQ(rig.mesh.triangle_count(), 9268);
  ExpectRigidWeights(rig);
  EXPECT_TRUE(seed->warnings.empty());
  EXPECT_TRUE(rig::HandleBones(seed->ik_handles).empty());

  const animation::Clip& clip = seed->clip;
  ASSERT_EQ(clip.tracks.size(), 5u);
  const int key_counts[5] = {4, 5, 5, 12, 6};
  for (int file_bone = 2; file_bone <= 6; ++file_bone) {
    const animation::Track& track = clip.tracks[static_cast<size_t>(file_bone - 2)];
    EXPECT_EQ(track.bone, rig.skeleton.FromSourceIndex(file_bone));
    EXPECT_EQ(track.keys.size(), static_cast<size_t>(key_counts[file_bone - 2]))
        << "bone " << file_bone;
    for (const animation::Key& key : track.keys) {
      EXPECT_EQ(key.interpolation, animation::Interpolation::kCatmullRom);
    }
  }
  const animation::Track* spin = clip.FindTrack(rig.skeleton.FromSourceIndex(6));
  ASSERT_NE(spin, nullptr);
  EXPECT_EQ(spin->keys[1].time, 0.5);
  EXPECT_EQ(spin->keys[1].xzx, Vec3(0, 0, -360));
  EXPECT_EQ(clip.FindTrack(rig.skeleton.FromSourceIndex(5))->keys[2].time, 1.5);
  EXPECT_EQ(clip.StartTime(), 0.0);
  EXPECT_EQ(clip.EndTime(), 6.0);
  EXPECT_EQ(clip.KeyCount(), 32);
}

TEST(SeedRigReaderShared, IkeaLamp) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/ikea-lamp.json");
  const Result<RigFile> seed = ReadShared("ikea-lamp.json");
  ASSERT_TRUE(seed.ok()) << seed.error().message;
  EXPECT_EQ(seed->rig.name, "ikea-lamp");
  EXPECT_EQ(seed->rig.skeleton.size(), 5);
  EXPECT_EQ(seed->rig.mesh.vertex_count(), 12440);
  EXPECT_EQ(seed->rig.mesh.triangle_count(), 23476);
  ExpectRigidWeights(seed->rig);
  EXPECT_EQ(rig::HandleBones(seed->ik_handles),
            std::vector<int>{seed->rig.skeleton.FromSourceIndex(4)});
  EXPECT_EQ(rig::HandleBones(seed->ik_handles), std::vector<int>{4});
  EXPECT_TRUE(seed->clip.tracks.empty());
  EXPECT_TRUE(seed->warnings.empty());
}

TEST(SeedRigReaderShared, BeastHasNoWeightsAndAWarning) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/beast.json");
  const Result<RigFile> seed = ReadShared("beast.json");
  ASSERT_TRUE(seed.ok()) << seed.error().message;
  EXPECT_EQ(seed->rig.skeleton.size(), 22);
  EXPECT_EQ(seed->rig.mesh.vertex_count(), 32311);
  EXPECT_EQ(seed->rig.mesh.triangle_count(), 64618);
  EXPECT_FALSE(seed->rig.has_weights());
  ASSERT_EQ(seed->warnings.size(), 1u);
  EXPECT_NE(seed->warnings[0].find("beast.dmat"), std::string::npos) << seed->warnings[0];
  EXPECT_NE(seed->warnings[0].find("beast.json: weights.file:"), std::string::npos);
  EXPECT_EQ(rig::HandleBones(seed->ik_handles), (std::vector<int>{21, 17, 8, 4, 11}));
  EXPECT_TRUE(seed->clip.tracks.empty());
}

}  // namespace
}  // namespace marionette::io
