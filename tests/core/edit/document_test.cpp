// Document: the pose shown at a time, and the revision that caches key on.
#include "core/edit/document.h"

#include <gtest/gtest.h>

#include <memory>

#include "core/edit/command.h"
#include "core/edit/interaction.h"
#include "core/edit/undo_stack.h"
#include "tests/support/rig_builders.h"

namespace marionette::edit {
namespace {

std::unique_ptr<Document> OneKeyChain() {
  DocumentState state;
  state.range = {.fps = 24.0, .start_frame = 0, .end_frame = 24};
  state.clip.tracks.push_back({.bone = 1, .keys = {{.time = 0, .xzx = Vec3(0, 30, 0)}}});
  return std::make_unique<Document>(testing::MakeChainRig(2, 1.0), state, "chain.json");
}

TEST(Document, PoseAtIsTheOverrideOrElseTheClip) {
  const std::unique_ptr<Document> document = OneKeyChain();
  EXPECT_EQ(document->PoseAt(0.5)[1], Vec3(0, 30, 0));
  EXPECT_EQ(document->PoseAt(0.5)[0], Vec3::Zero());
  EXPECT_EQ(document->rig_path(), "chain.json");  // opened from the rig itself
}

// Every command, undo, redo and interaction step gives a new revision; reading does not.
TEST(Document, EveryChangeGivesANewRevision) {
  const std::unique_ptr<Document> document = OneKeyChain();
  const uint64_t opened = document->revision();
  (void)document->PoseAt(0);
  EXPECT_EQ(document->revision(), opened);
  DocumentState after = document->state();
  after.range.end_frame = 48;
  UndoStack stack;
  ASSERT_TRUE(
      stack.Execute(document.get(), Command::FromStates("Range", document->state(), after)));
  const uint64_t executed = document->revision();
  EXPECT_NE(executed, opened);
  ASSERT_TRUE(stack.Undo(document.get()));
  EXPECT_NE(document->revision(), executed);
  EXPECT_NE(document->revision(), opened);  // the same state again, but a new revision
  Interaction drag(document.get(), "Drag");
  const uint64_t before_drag = document->revision();
  drag.Update([](DocumentState* state) { state->pose_override = {Vec3::Zero(), Vec3::Zero()}; });
  EXPECT_NE(document->revision(), before_drag);
  drag.Cancel();
}

TEST(Document, TwoDocumentsNeverShareARevision) {
  EXPECT_NE(OneKeyChain()->revision(), OneKeyChain()->revision());
}

}  // namespace
}  // namespace marionette::edit
