#include "core/edit/editor.h"

#include <gtest/gtest.h>

#include "core/animation/sample_track.h"
#include "core/character/default_character.h"
#include "core/character/humanoid_skeleton.h"
#include "core/edit/open_document.h"
#include "core/kinematics/euler_angles_to_transform.h"
#include "core/kinematics/forward_kinematics.h"
#include "core/kinematics/transformed_tips.h"
#include "tests/support/rig_builders.h"
#include "tests/support/test_data.h"
#include "tests/support/textured_fbx.h"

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

// Every playhead move goes through the Editor: one that goes nowhere keeps an unkeyed pose edit,
// one that moves drops it (as in Blender).
TEST(Editor, PlayheadMovesDropAnUnkeyedEditOnlyWhenThePlayheadMoves) {
  Editor e(ArmDocument());
  const std::vector<Vec3> rest = e.CurrentPose();
  e.BeginIkDrag(2);
  for (int i = 1; i <= 10; ++i) e.UpdateIkDrag(Vec3(3.0 - 0.03 * i, 0.05 * i, 0));
  ASSERT_TRUE(e.CommitDrag());
  const std::vector<Vec3> edited = e.CurrentPose();
  ASSERT_NE(edited, rest);
  e.StepFrames(-1);  // already on the first frame
  e.JumpToStart();
  EXPECT_FALSE(e.JumpToPreviousKey());  // no keys
  EXPECT_EQ(e.CurrentPose(), edited);
  e.StepFrames(1);
  EXPECT_EQ(e.timeline().CurrentFrame(e.document().state().range), 1);
  EXPECT_EQ(e.CurrentPose(), rest);
  e.JumpToEnd();
  EXPECT_EQ(e.timeline().CurrentFrame(e.document().state().range),
            e.document().state().range.end_frame);
  e.TogglePlay();
  EXPECT_TRUE(e.timeline().playing());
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
  e.SetPlayhead(0.51);  // off the frame, within 1/48 s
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

// An imported glTF character is posed by IK and keyed like any rig; its keys stay quaternions.
TEST(Editor, AGltfCharacterIsPosedByIkAndKeyedIntoItsQuaternionTrack) {
  MARIONETTE_REQUIRE_SHARED_DATA("gltf/RiggedFigure/RiggedFigure.glb");
  Result<OpenedDocument> opened =
      OpenDocument(testing::SharedDataPath("gltf/RiggedFigure/RiggedFigure.glb"));
  ASSERT_TRUE(opened.ok()) << opened.error().message;
  Editor e(std::move(opened->document));
  const rig::Skeleton& s = e.document().rig().skeleton;
  const int hand = s.FindBone("arm_joint_L_3");
  ASSERT_GE(hand, 0);
  e.SetPlayhead(0.5);
  const Vec3 start =
      kinematics::TransformedTips(s, e.CurrentTransforms())[static_cast<size_t>(hand)];
  const Vec3 target = start + Vec3(0.05, 0.05, 0.05);
  e.BeginIkDrag(hand);
  for (int i = 0; i < 20; ++i) e.UpdateIkDrag(target);
  ASSERT_TRUE(e.CommitDrag());
  const Vec3 reached =
      kinematics::TransformedTips(s, e.CurrentTransforms())[static_cast<size_t>(hand)];
  EXPECT_LT((reached - target).norm(), 1e-3);
  const std::vector<Vec3> posed = e.CurrentPose();
  ASSERT_TRUE(e.InsertKeys());
  e.SetPlayhead(0.0);
  e.SetPlayhead(0.5);  // the keys, not the unkeyed edit, now give the pose
  const std::vector<Vec3> keyed = e.CurrentPose();
  for (int b = 0; b < s.size(); ++b) {
    const Mat3 a = kinematics::EulerAnglesToRotation(posed[static_cast<size_t>(b)]);
    const Mat3 k = kinematics::EulerAnglesToRotation(keyed[static_cast<size_t>(b)]);
    EXPECT_LT((a - k).norm(), 1e-12) << s.bone(b).name;
  }
  int quaternion_tracks = 0;
  for (const animation::Track& track : e.document().state().clip.tracks) {
    if (!track.quaternion) continue;
    ++quaternion_tracks;
    const bool keyed_at_half = std::any_of(track.keys.begin(), track.keys.end(),
                                           [](const animation::Key& k) { return k.time == 0.5; });
    EXPECT_TRUE(keyed_at_half) << s.bone(track.bone).name;
  }
  EXPECT_GT(quaternion_tracks, 10);  // the imported tracks took the keys and stayed quaternions
}

// Fox's hips carry a translation track (the walk's bounce): G moves them, and with them the whole
// body, by exactly the dragged offset; the move is one undo step, shown until the playhead moves
// unless keyed, and keying it puts a translation key at the playhead. Bones without a
// translation track are rotation-only.
TEST(Editor, GMovesABoneWithATranslationTrackAndKeysIt) {
  MARIONETTE_REQUIRE_SHARED_DATA("gltf/Fox/Fox.glb");
  Result<OpenedDocument> opened = OpenDocument(testing::SharedDataPath("gltf/Fox/Fox.glb"));
  ASSERT_TRUE(opened.ok()) << opened.error().message;
  Editor e(std::move(opened->document));
  const rig::Skeleton& s = e.document().rig().skeleton;
  const int hips = s.FindBone("b_Hip_01"), head = s.FindBone("b_Head_05");
  ASSERT_GE(hips, 0);
  EXPECT_TRUE(e.CanTranslate(hips));
  EXPECT_FALSE(e.CanTranslate(head));
  e.SetPlayhead(1.0);
  const DocumentState before = e.document().state();
  const auto tail = [&](int b) {
    return Vec3(e.CurrentTransforms()[static_cast<size_t>(b)] * s.bone(b).rest_T.translation());
  };
  const Vec3 hips_at = tail(hips), head_at = tail(head), offset(5, -3, 2);
  e.BeginTranslate(hips);
  e.UpdateTranslate(offset);
  ASSERT_TRUE(e.CommitDrag());
  EXPECT_NEAR((tail(hips) - (hips_at + offset)).norm(), 0, 1e-9);
  EXPECT_NEAR((tail(head) - (head_at + offset)).norm(), 0, 1e-9);
  ASSERT_TRUE(e.Undo());
  EXPECT_EQ(e.document().state(), before);
  ASSERT_TRUE(e.Redo());
  ASSERT_TRUE(e.InsertKeys());
  e.SetPlayhead(0.0);
  e.SetPlayhead(1.0);  // the key, not the unkeyed edit, now gives the move
  EXPECT_NEAR((tail(hips) - (hips_at + offset)).norm(), 0, 1e-9);
  const animation::VectorTrack* track = e.document().state().clip.FindTranslation(hips);
  ASSERT_NE(track, nullptr);
  EXPECT_TRUE(std::any_of(track->keys.begin(), track->keys.end(),
                          [](const animation::VectorKey& k) { return k.time == 1.0; }));
  ASSERT_TRUE(e.Undo());
  ASSERT_TRUE(e.Undo());
  EXPECT_EQ(e.document().state(), before);
}

// With auto-key on, a committed G keys the moved bone at the playhead; a cancelled one leaves
// nothing.
TEST(Editor, AutoKeyKeysAMovedBoneAndCancelLeavesNothing) {
  MARIONETTE_REQUIRE_SHARED_DATA("gltf/Fox/Fox.glb");
  Result<OpenedDocument> opened = OpenDocument(testing::SharedDataPath("gltf/Fox/Fox.glb"));
  ASSERT_TRUE(opened.ok()) << opened.error().message;
  Editor e(std::move(opened->document));
  const int hips = e.document().rig().skeleton.FindBone("b_Hip_01");
  const DocumentState before = e.document().state();
  e.SetPlayhead(0.51);  // between the hips' keys (every 1/24 s)
  e.BeginTranslate(hips);
  e.UpdateTranslate(Vec3(1, 1, 1));
  e.CancelDrag();
  EXPECT_EQ(e.document().state(), before);
  e.auto_key = true;
  e.BeginTranslate(hips);
  e.UpdateTranslate(Vec3(0, 4, 0));
  ASSERT_TRUE(e.CommitDrag());
  EXPECT_TRUE(e.document().state().translation_override.empty());
  const animation::VectorTrack* track = e.document().state().clip.FindTranslation(hips);
  ASSERT_NE(track, nullptr);
  ASSERT_NE(before.clip.FindTranslation(hips), nullptr);
  const size_t keys = before.clip.FindTranslation(hips)->keys.size();
  EXPECT_EQ(track->keys.size(), keys + 1);
  EXPECT_EQ(e.document().state().clip.tracks, before.clip.tracks);  // no rotation key
}

// Switching clips is one undo step: the range follows the clip, keys made on one clip stay with
// it, and undo gives back the exact state.
TEST(Editor, SwitchingClipsIsUndoableAndKeepsEachClipsKeys) {
  MARIONETTE_REQUIRE_SHARED_DATA("gltf/Fox/Fox.glb");
  Result<OpenedDocument> opened = OpenDocument(testing::SharedDataPath("gltf/Fox/Fox.glb"));
  ASSERT_TRUE(opened.ok()) << opened.error().message;
  Editor e(std::move(opened->document));
  EXPECT_EQ(e.clip_index(), 0);
  const auto last_frame = [&] {
    return static_cast<int>(std::ceil(e.document().state().clip.EndTime() * 24 - 1e-9));
  };
  EXPECT_EQ(e.document().state().range.end_frame, last_frame());  // Survey
  const DocumentState survey = e.document().state();
  EXPECT_FALSE(e.SwitchClip(0));
  EXPECT_FALSE(e.SwitchClip(3));
  ASSERT_TRUE(e.SwitchClip(2));
  EXPECT_EQ(e.document().state().clip.name, "Run");
  EXPECT_EQ(e.document().state().range.end_frame, last_frame());
  EXPECT_LT(last_frame(), 30);  // Run: 1.1583 s
  EXPECT_EQ(e.history().Labels().back(), "Switch to clip Run");
  e.SetPlayhead(0.5);
  ASSERT_TRUE(e.InsertKeys());
  const animation::Clip run = e.document().state().clip;
  ASSERT_TRUE(e.SwitchClip(0));
  EXPECT_EQ(e.document().state().clip, survey.clip);
  ASSERT_TRUE(e.SwitchClip(2));
  EXPECT_EQ(e.document().state().clip, run);  // the key stayed with Run
  for (int i = 0; i < 4; ++i) ASSERT_TRUE(e.Undo());
  EXPECT_EQ(e.document().state(), survey);
}

// The same with an FBX file of two animation stacks (the Maya sausage's wiggle and the wiggle
// reversed, written by assimp): its clips are the stacks, switched and undone as glTF's.
TEST(Editor, AnFbxFilesStacksAreClipsToSwitch) {
  const std::string source = "fbx/ufbx/maya_game_sausage_7500_ascii_wiggle.fbx";
  MARIONETTE_REQUIRE_SHARED_DATA(source);
  const std::string path = testing::MakeTempDir("fbx-clips") + "/two.fbx";
  std::string error;
  ASSERT_TRUE(testing::WriteFbxWithAReversedClip(testing::SharedDataPath(source), path, &error))
      << error;
  Result<OpenedDocument> opened = OpenDocument(path);
  ASSERT_TRUE(opened.ok()) << opened.error().message;
  Editor e(std::move(opened->document));
  ASSERT_EQ(e.ClipNames(), (std::vector<std::string>{"wiggle", "reversed"}));
  const DocumentState wiggle = e.document().state();
  ASSERT_TRUE(e.SwitchClip(1));
  const animation::Clip& reversed = e.document().state().clip;
  EXPECT_EQ(reversed.name, "reversed");
  const int joint = e.document().rig().skeleton.FindBone("joint2");
  const animation::Track* a = wiggle.clip.FindTrack(joint);
  const animation::Track* b = reversed.FindTrack(joint);
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  ASSERT_EQ(a->keys.size(), b->keys.size());
  for (size_t k = 0; k < a->keys.size(); ++k) {  // the same keys, the other way round
    EXPECT_EQ(b->keys[k].time, a->keys[k].time);
    const Vec4& q = b->keys[k].rotation;
    const Vec4& r = a->keys[a->keys.size() - 1 - k].rotation;
    EXPECT_LT(std::min((q - r).norm(), (q + r).norm()), 1e-6);  // q and −q: one rotation
  }
  ASSERT_TRUE(e.Undo());
  EXPECT_EQ(e.document().state(), wiggle);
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

// The default character's skeleton and handles (hands to the clavicle, planted feet to the
// thigh), without its mesh.
std::unique_ptr<Document> HumanoidDocument() {
  rig::Rig rig;
  rig.skeleton = character::HumanoidSkeleton();
  DocumentState state;
  for (const char* hand : {"hand.L", "hand.R"}) {
    state.handles.push_back({rig.skeleton.FindBone(hand), false, character::kHandChain});
  }
  for (const char* foot : {"foot.L", "foot.R"}) {
    state.handles.push_back({rig.skeleton.FindBone(foot), true, character::kFootChain});
  }
  return std::make_unique<Document>(std::move(rig), state, "humanoid.keys.json");
}

// Dragging a foot up moves its target 2 mm a frame; holding the mouse still then lets the solve
// finish over the next frames, the residual falling every frame.
TEST(Editor, ADraggedFootBendsItsKneeAndHoldingStillFinishesTheSolve) {
  Editor e(HumanoidDocument());
  const rig::Skeleton& s = e.document().rig().skeleton;
  const int foot = s.FindBone("foot.L"), shin = s.FindBone("shin.L");
  const Vec3 start = TipOf(e, foot), other = TipOf(e, s.FindBone("toe.R"));
  e.BeginIkDrag(foot);
  const Vec3 target = start + Vec3(0, 0.25, -0.05);
  for (int i = 1; i <= 60; ++i) e.UpdateIkDrag(start + (i / 60.0) * (target - start));
  std::vector<double> residuals;
  for (int frame = 0; frame < 30; ++frame) {
    const ik::IkResult r = e.UpdateIkDrag(target);
    residuals.push_back(r.residual);
    if (r.stop_reason == ik::StopReason::kConverged) break;
  }
  std::printf("foot drag: knee %.1f deg, residual after the moves %.3g, then %zu frames to %.3g\n",
              e.CurrentPose()[static_cast<size_t>(shin)].y(), residuals.front(), residuals.size(),
              residuals.back());
  for (size_t k = 1; k < residuals.size(); ++k) EXPECT_LE(residuals[k], residuals[k - 1]);
  EXPECT_LE(residuals.back(), 1e-6 * s.RestSize());
  EXPECT_GE(e.CurrentPose()[static_cast<size_t>(shin)].y(), 25.0);
  EXPECT_EQ(TipOf(e, s.FindBone("toe.R")), other);  // the other leg is outside the chain
  EXPECT_EQ(e.IkDragChain(), (std::vector<int>{foot, shin, s.FindBone("thigh.L")}));
  EXPECT_TRUE(e.CommitDrag());
  EXPECT_TRUE(e.IkDragChain().empty());
}

// A frame whose solve ran out of time gives the next one twice the budget, up to 8 times the
// base; a frame that ends otherwise (here converged at a target already reached) goes back to it.
TEST(Editor, AnIkDragFrameThatRunsOutOfTimeDoublesTheNextBudgetUpToEightTimes) {
  Editor e(HumanoidDocument());
  const int foot = e.document().rig().skeleton.FindBone("foot.L");
  const Vec3 start = TipOf(e, foot);
  const double tiny = 1e-3;  // µs: every solve runs past it
  EXPECT_EQ(e.NextIkDragBudget(tiny), tiny);
  e.BeginIkDrag(foot);
  std::vector<double> budgets;
  for (int frame = 0; frame < 5; ++frame) {
    EXPECT_EQ(e.UpdateIkDrag(start + Vec3(0, 0.2, 0), tiny).stop_reason, ik::StopReason::kBudget);
    budgets.push_back(e.NextIkDragBudget(tiny) / tiny);
  }
  EXPECT_EQ(budgets, (std::vector<double>{2, 4, 8, 8, 8}));
  const double ample = 1e6;
  const ik::IkResult still = e.UpdateIkDrag(TipOf(e, foot), ample);
  EXPECT_EQ(still.stop_reason, ik::StopReason::kConverged);
  EXPECT_EQ(e.NextIkDragBudget(ample), ample);
  EXPECT_TRUE(e.CommitDrag());
  EXPECT_EQ(e.NextIkDragBudget(tiny), tiny);
}

TEST(Editor, ChainLengthAndPositionOnlyPinAreOneUndoStepEach) {
  Editor e(HumanoidDocument());
  const int foot = e.document().rig().skeleton.FindBone("foot.L");
  const DocumentState before = e.document().state();
  EXPECT_TRUE(e.SetHandleChain(foot, 5));
  EXPECT_FALSE(e.SetHandleChain(foot, 5));   // no change, no step
  EXPECT_FALSE(e.SetHandleChain(foot, -1));  // refused
  EXPECT_FALSE(e.SetHandleChain(0, 2));      // the hips have no handle
  EXPECT_TRUE(e.SetPinPositionOnly(foot, true));
  EXPECT_EQ(rig::FindHandle(e.document().state().handles, foot)->chain, 5);
  EXPECT_TRUE(rig::FindHandle(e.document().state().handles, foot)->position_only);
  EXPECT_EQ(e.history().Labels(),
            (std::vector<std::string>{"Set IK chain length", "Pin position only"}));
  EXPECT_TRUE(e.Undo());
  EXPECT_TRUE(e.Undo());
  EXPECT_EQ(e.document().state(), before);
}

}  // namespace
}  // namespace marionette::edit

namespace marionette::edit {
namespace {

// Bone 1 keyed (0, 0, 0) at 0 s and (90, 0, 0) at 1 s, the playhead at 0.5 s (frame 12).
std::unique_ptr<Editor> TwistEditor() {
  auto editor = std::make_unique<Editor>(ArmDocument());
  editor->SetPlayhead(0.0);
  editor->selection().bones = {1};
  editor->BeginRotate(1);
  editor->UpdateRotate(Vec3(0, 0, 0));
  editor->CommitDrag();
  editor->InsertKeys();
  editor->SetPlayhead(1.0);
  editor->BeginRotate(1);
  editor->UpdateRotate(Vec3(90, 0, 0));
  editor->CommitDrag();
  editor->InsertKeys();
  editor->SetPlayhead(0.5);
  return editor;
}

TEST(Editor, TheBreakdownBlendsTheNeighbouringKeysAsOneStep) {
  std::unique_ptr<Editor> e = TwistEditor();
  const size_t steps = e->history().Labels().size();
  e->BeginBreakdown();
  EXPECT_TRUE(e->breakdown_open());
  for (const double f : {0.1, 0.9, 1.5, 2.0, 0.25}) e->UpdateBreakdown(f);
  EXPECT_NEAR(e->CurrentPose()[1][0], 22.5, 1e-9);
  EXPECT_EQ(e->CurrentPose()[2], Vec3::Zero());  // not selected: unchanged
  EXPECT_TRUE(e->CommitDrag());
  EXPECT_EQ(e->history().Labels().size(), steps + 1);
  EXPECT_EQ(e->history().Labels().back(), "Breakdown");
  EXPECT_EQ(e->document().state().clip.KeyCount(), 2);  // auto-key off: an unkeyed edit
  EXPECT_TRUE(e->Undo());
  EXPECT_NEAR(e->CurrentPose()[1][0], 45, 1e-9);  // the Catmull-Rom curve between the keys
}

TEST(Editor, TheBreakdownKeysWithAutoKeyAndCancelRestores) {
  std::unique_ptr<Editor> e = TwistEditor();
  e->BeginBreakdown();
  e->UpdateBreakdown(1.5);
  e->CancelDrag();
  EXPECT_NEAR(e->CurrentPose()[1][0], 45, 1e-9);
  e->auto_key = true;
  e->BeginBreakdown();
  e->UpdateBreakdown(1.5);  // 50 % overshoot: 135°
  EXPECT_TRUE(e->CommitDrag());
  const animation::Track* track = e->document().state().clip.FindTrack(1);
  ASSERT_NE(track, nullptr);
  ASSERT_EQ(track->keys.size(), 3u);
  EXPECT_NEAR(track->keys[1].xzx[0], 135, 1e-9);
  EXPECT_NEAR(track->keys[1].time, 0.5, 1e-12);
}

}  // namespace
}  // namespace marionette::edit
