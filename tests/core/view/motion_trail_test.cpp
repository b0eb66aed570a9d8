// MotionTrail: a bone's tip over the range, cached until the document changes.
#include "core/view/motion_trail.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "core/edit/command.h"
#include "core/edit/undo_stack.h"
#include "tests/support/rig_builders.h"

namespace marionette::view {
namespace {

// The float FK's contract (forward_kinematics_f.h) on these 2-unit chains: 1e-6 × (1 + 2).
constexpr double kFloatFk = 3e-6;

// A two-bone chain (length 1 each, along +x) whose root bends 0° -> 90° (θ2, linear) over 1 s,
// keyed 4 frames at 4 fps.
std::unique_ptr<edit::Document> BendingChain() {
  rig::Rig rig;
  rig.skeleton = testing::MakeChain(2, 1.0);
  edit::DocumentState state;
  state.range = {.fps = 4.0, .start_frame = 0, .end_frame = 4};
  state.clip.tracks.push_back(
      {.bone = 0,
       .keys = {
           {.time = 0, .xzx = Vec3::Zero(), .interpolation = animation::Interpolation::kLinear},
           {.time = 1, .xzx = Vec3(0, 90, 0)}}});
  return std::make_unique<edit::Document>(std::move(rig), std::move(state), "chain.json");
}

TEST(MotionTrail, FollowsTheTipAtEveryFrameOfTheRange) {
  const std::unique_ptr<edit::Document> document = BendingChain();
  MotionTrail trail;
  const std::vector<Vec3>& points = trail.Points(*document, 1);
  ASSERT_EQ(points.size(), 5u);
  for (int f = 0; f <= 4; ++f) {
    const double a = f * 22.5 * M_PI / 180;  // 22.5° per frame
    EXPECT_NEAR((points[static_cast<size_t>(f)] - Vec3(2 * std::cos(a), 2 * std::sin(a), 0)).norm(),
                0, kFloatFk)
        << "frame " << f;
  }
}

TEST(MotionTrail, IsRecomputedOnlyWhenTheDocumentOrTheBoneChanges) {
  const std::unique_ptr<edit::Document> document = BendingChain();
  MotionTrail trail;
  const std::vector<Vec3>* first = &trail.Points(*document, 1);
  const Vec3 end = first->back();
  EXPECT_EQ(&trail.Points(*document, 1), first);
  EXPECT_NEAR((trail.Points(*document, 0).back() - Vec3(0, 1, 0)).norm(), 0, kFloatFk);
  EXPECT_NEAR((trail.Points(*document, 1).back() - end).norm(), 0, kFloatFk);
  // A command that moves the last key to 45° changes the revision, so the trail follows.
  edit::DocumentState after = document->state();
  after.clip.tracks[0].keys[1].xzx = Vec3(0, 45, 0);
  const uint64_t revision = document->revision();
  edit::UndoStack stack;
  ASSERT_TRUE(stack.Execute(document.get(),
                            edit::Command::FromStates("Move key", document->state(), after)));
  EXPECT_NE(document->revision(), revision);
  const double c = std::sqrt(0.5);
  EXPECT_NEAR((trail.Points(*document, 1).back() - Vec3(2 * c, 2 * c, 0)).norm(), 0, kFloatFk);
  ASSERT_TRUE(stack.Undo(document.get()));
  EXPECT_NEAR((trail.Points(*document, 1).back() - end).norm(), 0, kFloatFk);
}

// Two documents never share a revision, so a trail cached for one is not shown for another, even
// when the other is opened in its place with the same bone selected.
TEST(MotionTrail, ANewDocumentIsNeverMistakenForTheOldOne) {
  MotionTrail trail;
  const std::unique_ptr<edit::Document> first = BendingChain();
  const Vec3 bent = trail.Points(*first, 1).back();
  std::unique_ptr<edit::Document> second = BendingChain();
  edit::DocumentState still = second->state();
  still.clip.tracks[0].keys[1].xzx = Vec3::Zero();  // the second one does not bend
  edit::UndoStack stack;
  ASSERT_TRUE(
      stack.Execute(second.get(), edit::Command::FromStates("Flatten", second->state(), still)));
  EXPECT_NE(first->revision(), second->revision());
  EXPECT_NEAR((bent - Vec3(0, 2, 0)).norm(), 0, kFloatFk);
  EXPECT_NEAR((trail.Points(*second, 1).back() - Vec3(2, 0, 0)).norm(), 0, kFloatFk);
}

}  // namespace
}  // namespace marionette::view
