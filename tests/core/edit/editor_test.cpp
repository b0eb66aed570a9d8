#include "core/edit/editor.h"

#include <gtest/gtest.h>

#include "core/kinematics/forward_kinematics.h"
#include "core/kinematics/transformed_tips.h"
#include "tests/support/rig_builders.h"

namespace marionette::edit {
namespace {

std::unique_ptr<Document> ArmDocument() {
  rig::Rig rig;
  rig.skeleton = testing::MakeChain(3, 1.0);
  DocumentState state;
  state.handles = {{2, false}, {0, false}};
  return std::make_unique<Document>(std::move(rig), state, "arm.keys.json");
}

Vec3 TipOf(const Editor& e, int bone) {
  AffineList t;
  kinematics::ForwardKinematics(e.document().rig().skeleton,
                                kinematics::PoseFromEulerAngles(e.CurrentPose()), &t);
  return kinematics::TransformedTips(e.document().rig().skeleton, t)[static_cast<size_t>(bone)];
}

TEST(Editor, IkDragIsOneStepAndUndoRestoresThePose) {
  Editor e(ArmDocument());
  const std::vector<Vec3> before = e.CurrentPose();
  e.BeginIkDrag(2);
  for (int i = 1; i <= 30; ++i) e.UpdateIkDrag(Vec3(3.0 - 0.03 * i, 0.05 * i, 0));
  EXPECT_FALSE(e.Undo());  // refused during the drag
  EXPECT_TRUE(e.CommitDrag());
  EXPECT_NEAR((TipOf(e, 2) - Vec3(2.1, 1.5, 0)).norm(), 0, 1e-5);
  EXPECT_EQ(e.history().Labels(), std::vector<std::string>{"Drag bone_2"});
  EXPECT_TRUE(e.dirty());
  EXPECT_TRUE(e.Undo());
  EXPECT_EQ(e.CurrentPose(), before);
}

TEST(Editor, PinnedHandleHoldsWhileAnotherIsDragged) {
  Editor e(ArmDocument());
  e.TogglePin(0);
  const Vec3 pinned = TipOf(e, 0);
  e.BeginIkDrag(2);
  for (int i = 1; i <= 20; ++i) e.UpdateIkDrag(Vec3(2.5, 0.05 * i, 0.5));
  e.CommitDrag();
  EXPECT_LE((TipOf(e, 0) - pinned).norm(), 1e-5);
}

TEST(Editor, InsertKeyAfterAnIkDragKeysEveryBoneTheDragMoved) {
  Editor e(ArmDocument());
  e.BeginIkDrag(2);
  for (int i = 1; i <= 20; ++i) e.UpdateIkDrag(Vec3(3.0 - 0.03 * i, 0.04 * i, 0));
  e.CommitDrag();
  const Vec3 dragged = TipOf(e, 2);
  e.selection().bones = {2};  // only the handle's bone is selected, as after a viewport drag
  ASSERT_TRUE(e.InsertKeys());
  std::vector<int> keyed;
  for (const animation::Track& track : e.document().state().clip.tracks)
    keyed.push_back(track.bone);
  EXPECT_EQ(keyed, (std::vector<int>{0, 1, 2}));
  e.SetPlayhead(0.5);  // the keys, not an unkeyed edit, now hold the pose
  EXPECT_LE((TipOf(e, 2) - dragged).norm(), 1e-12);
}

TEST(Editor, PosingWithoutAutoKeyShowsTheEditUntilThePlayheadMoves) {
  Editor e(ArmDocument());
  e.BeginRotate(1);
  e.UpdateRotate(Vec3(0, 45, 0));
  e.CommitDrag();
  EXPECT_EQ(e.CurrentPose()[1], Vec3(0, 45, 0));
  EXPECT_TRUE(e.document().state().clip.tracks.empty());
  e.SetPlayhead(0.5);
  EXPECT_EQ(e.CurrentPose()[1], Vec3::Zero());  // unkeyed edit discarded
}

TEST(Editor, AutoKeyWritesAKeyAtThePlayheadOnCommit) {
  Editor e(ArmDocument());
  e.auto_key = true;
  e.SetPlayhead(0.5);
  e.BeginRotate(1);
  e.UpdateRotate(Vec3(0, 30, 0));
  e.UpdateRotate(Vec3(0, 45, 0));
  EXPECT_TRUE(e.CommitDrag());
  ASSERT_EQ(e.document().state().clip.tracks.size(), 1u);
  EXPECT_EQ(e.document().state().clip.tracks[0].bone, 1);
  EXPECT_EQ(e.document().state().clip.tracks[0].keys[0].time, 0.5);
  EXPECT_EQ(e.document().state().clip.tracks[0].keys[0].xzx, Vec3(0, 45, 0));
  EXPECT_EQ(e.history().Labels().size(), 1u);  // the pose change and its key: one step
  e.Undo();
  EXPECT_TRUE(e.document().state().clip.tracks.empty());
}

TEST(Editor, InsertMoveDeleteKeysAndRotationLimits) {
  Editor e(ArmDocument());
  e.selection().bones = {1};
  e.BeginRotate(1);
  e.UpdateRotate(Vec3(0, 500, 0));  // clamped to the ±180 limits
  e.CommitDrag();
  EXPECT_EQ(e.CurrentPose()[1].y(), 180);
  EXPECT_TRUE(e.InsertKeys());
  ASSERT_EQ(e.document().state().clip.tracks.size(), 1u);
  e.selection().keys = {{1, 0.0}};
  e.BeginMoveKeys();
  e.UpdateMoveKeys(0.26, true);  // snapped to frame 6 at 24 fps
  e.UpdateMoveKeys(0.51, true);  // frame 12
  EXPECT_TRUE(e.CommitDrag());
  EXPECT_DOUBLE_EQ(e.document().state().clip.tracks[0].keys[0].time, 0.5);
  EXPECT_EQ(e.selection().keys[0].time, 0.5);
  EXPECT_TRUE(e.DeleteSelectedKeys());
  EXPECT_TRUE(e.document().state().clip.tracks.empty());
  EXPECT_EQ(e.history().Labels().size(), 4u);
}

TEST(Editor, DeleteKeysAtPlayheadTakesTheSelectedBonesKeysWithinHalfAFrame) {
  Editor e(ArmDocument());          // 24 fps: half a frame is 1/48 s
  ASSERT_TRUE(e.InsertKeys(true));  // bones 0, 1, 2 at 0 s
  e.SetPlayhead(0.5);
  e.selection().bones = {1};
  ASSERT_TRUE(e.InsertKeys());  // bone 1 at 0.5 s
  e.selection().keys = {{0, 0.0}, {1, 0.5}};
  e.timeline().SetPlayhead(0.51, e.document().state().range);  // off the frame, within 1/48 s
  EXPECT_TRUE(e.DeleteKeysAtPlayhead());
  ASSERT_EQ(e.document().state().clip.FindTrack(1)->keys.size(), 1u);
  EXPECT_EQ(e.document().state().clip.FindTrack(1)->keys[0].time, 0.0);
  EXPECT_EQ(e.selection().keys, (std::vector<KeyRef>{{0, 0.0}}));
  EXPECT_FALSE(e.DeleteKeysAtPlayhead());  // nothing left there: no step
  EXPECT_EQ(e.history().Labels().size(), 3u);
  e.selection().bones.clear();  // none selected: every bone's keys
  e.SetPlayhead(0.0);
  EXPECT_TRUE(e.DeleteKeysAtPlayhead());
  EXPECT_TRUE(e.document().state().clip.tracks.empty());
  e.Undo();
  EXPECT_EQ(e.document().state().clip.KeyCount(), 3);
}

TEST(Editor, CancelledDragLeavesNoStep) {
  Editor e(ArmDocument());
  e.BeginRotate(0);
  e.UpdateRotate(Vec3(10, 20, 30));
  e.CancelDrag();
  EXPECT_EQ(e.CurrentPose()[0], Vec3::Zero());
  EXPECT_FALSE(e.history().CanUndo());
  EXPECT_FALSE(e.dirty());
}

TEST(Editor, HandlesToggleAndSaveClearsDirty) {
  Editor e(ArmDocument());
  EXPECT_TRUE(e.ToggleHandle(1));
  EXPECT_EQ(e.document().state().handles.size(), 3u);
  EXPECT_TRUE(e.ToggleHandle(1));
  EXPECT_EQ(e.document().state().handles.size(), 2u);
  e.MarkSaved("other.keys.json");
  EXPECT_FALSE(e.dirty());
  EXPECT_EQ(e.document().path(), "other.keys.json");
  e.Undo();
  EXPECT_TRUE(e.dirty());
}

}  // namespace
}  // namespace marionette::edit
