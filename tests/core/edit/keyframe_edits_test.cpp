#include "core/edit/keyframe_edits.h"

#include <gtest/gtest.h>

namespace marionette::edit {
namespace {

using animation::Interpolation;

std::vector<Vec3> Pose(double base) {
  return {Vec3(base, 0, 0), Vec3(base + 1, 0, 0), Vec3(base + 2, 0, 0)};
}

TEST(KeyframeEdits, InsertKeepsTracksAndKeysSortedAndOverwritesInPlace) {
  DocumentState s;
  const std::vector<int> bones = {2, 0};
  InsertKeys(&s, bones, 1.0, Pose(10));
  InsertKeys(&s, bones, 0.5, Pose(20), Interpolation::kLinear);
  ASSERT_EQ(s.clip.tracks.size(), 2u);
  EXPECT_EQ(s.clip.tracks[0].bone, 0);
  EXPECT_EQ(s.clip.tracks[1].bone, 2);
  EXPECT_EQ(s.clip.tracks[1].keys[0].time, 0.5);
  EXPECT_EQ(s.clip.tracks[1].keys[0].xzx, Vec3(22, 0, 0));
  EXPECT_EQ(s.clip.tracks[1].keys[0].interpolation, Interpolation::kLinear);
  InsertKeys(&s, bones, 0.5, Pose(30));  // same time: overwritten, keeps its interpolation
  EXPECT_EQ(s.clip.tracks[1].keys.size(), 2u);
  EXPECT_EQ(s.clip.tracks[1].keys[0].xzx, Vec3(32, 0, 0));
  EXPECT_EQ(s.clip.tracks[1].keys[0].interpolation, Interpolation::kLinear);
}

TEST(KeyframeEdits, KeysOnAQuaternionTrackHoldTheRotationAsAQuaternion) {
  DocumentState s;
  animation::Track imported{1, {}, true};
  imported.keys.push_back({0.0, Vec3::Zero(), Interpolation::kStep});
  s.clip.tracks.push_back(imported);
  std::vector<Vec3> pose(3, Vec3::Zero());
  pose[1] = Vec3(0, 90, 0);  // R(0, 90, 0) = Rz(90°): (0, 0, sin 45°, cos 45°)
  InsertKeys(&s, std::vector<int>{1}, 1.0, pose);
  ASSERT_EQ(s.clip.tracks.size(), 1u);
  const animation::Track& track = s.clip.tracks[0];
  EXPECT_TRUE(track.quaternion);
  ASSERT_EQ(track.keys.size(), 2u);
  const double h = std::sqrt(0.5);
  EXPECT_NEAR((track.keys[1].rotation - Vec4(0, 0, h, h)).norm(), 0, 1e-15);
  EXPECT_EQ(track.keys[1].interpolation, Interpolation::kLinear);
  InsertKeys(&s, std::vector<int>{1}, 0.0, pose);  // over the step key: it stays a step key
  EXPECT_EQ(track.keys[0].interpolation, Interpolation::kStep);
  EXPECT_NEAR((track.keys[0].rotation - Vec4(0, 0, h, h)).norm(), 0, 1e-15);
}

TEST(KeyframeEdits, DeleteRemovesEmptyTracks) {
  DocumentState s;
  const std::vector<int> bones = {1};
  InsertKeys(&s, bones, 1.0, Pose(0));
  const std::vector<KeyRef> refs = {{1, 1.0}, {5, 3.0}};
  DeleteKeys(&s, refs);
  EXPECT_TRUE(s.clip.tracks.empty());
}

TEST(KeyframeEdits, MoveSnapsToFramesReplacesLandedKeysAndStaysNonNegative) {
  DocumentState s;
  const std::vector<int> bones = {0};
  InsertKeys(&s, bones, 0.0, Pose(0));
  InsertKeys(&s, bones, 1.0, Pose(10));
  InsertKeys(&s, bones, 2.0, Pose(20));
  const std::vector<KeyRef> moved = {{0, 2.0}};
  const std::vector<KeyRef> refs = MoveKeys(&s, moved, -0.99, 24.0);  // 1.01 s -> frame 24 = 1 s
  ASSERT_EQ(refs.size(), 1u);
  EXPECT_DOUBLE_EQ(refs[0].time, 1.0);
  ASSERT_EQ(s.clip.tracks[0].keys.size(), 2u);  // the key at 1 s was replaced
  EXPECT_EQ(s.clip.tracks[0].keys[1].xzx, Vec3(20, 0, 0));
  // A key already at 0 s moved earlier stays at 0 s, unchanged.
  const std::vector<KeyRef> early = {{0, 0.0}};
  const std::vector<KeyRef> stayed = MoveKeys(&s, early, -5.0, 0.0);
  EXPECT_EQ(s.clip.tracks[0].keys[0].time, 0.0);
  ASSERT_EQ(stayed.size(), 1u);
  EXPECT_EQ(stayed[0], (KeyRef{0, 0.0}));
  ASSERT_EQ(s.clip.tracks[0].keys.size(), 2u);
  EXPECT_EQ(s.clip.tracks[0].keys[0].xzx, Vec3(0, 0, 0));
  // The key at 1 s moved by −5 s stops at 0 s and replaces the key there.
  const std::vector<KeyRef> second = {{0, 1.0}};
  const std::vector<KeyRef> clamped = MoveKeys(&s, second, -5.0, 0.0);
  ASSERT_EQ(clamped.size(), 1u);
  EXPECT_EQ(clamped[0], (KeyRef{0, 0.0}));
  ASSERT_EQ(s.clip.tracks[0].keys.size(), 1u);
  EXPECT_EQ(s.clip.tracks[0].keys[0].time, 0.0);
  EXPECT_EQ(s.clip.tracks[0].keys[0].xzx, Vec3(20, 0, 0));
  const std::vector<KeyRef> later = {{0, 0.0}};
  MoveKeys(&s, later, 0.3, 0.0);  // no snapping
  EXPECT_DOUBLE_EQ(s.clip.tracks[0].keys[0].time, 0.3);
}

TEST(KeyframeEdits, SetInterpolationAndAllKeys) {
  DocumentState s;
  const std::vector<int> bones = {0, 1};
  InsertKeys(&s, bones, 0.0, Pose(0));
  InsertKeys(&s, bones, 1.0, Pose(1));
  const std::vector<KeyRef> refs = {{1, 0.0}};
  SetInterpolation(&s, refs, Interpolation::kStep);
  EXPECT_EQ(s.clip.tracks[1].keys[0].interpolation, Interpolation::kStep);
  EXPECT_EQ(s.clip.tracks[0].keys[0].interpolation, Interpolation::kCatmullRom);
  EXPECT_EQ(AllKeys(s.clip).size(), 4u);
}

}  // namespace
}  // namespace marionette::edit
