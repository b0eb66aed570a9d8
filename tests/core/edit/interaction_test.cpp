#include "core/edit/interaction.h"

#include <gtest/gtest.h>

#include "tests/support/rig_builders.h"

namespace marionette::edit {
namespace {

Document MakeDocument() {
  rig::Rig rig;
  rig.skeleton = testing::MakeChain(3, 1.0);
  return Document(std::move(rig), DocumentState{}, "");
}

void SetBoneAngle(DocumentState* s, int bone, double degrees) {
  if (s->pose_override.empty()) s->pose_override.assign(3, Vec3::Zero());
  s->pose_override[static_cast<size_t>(bone)].y() = degrees;
}

TEST(Interaction, HundredUpdatesMakeOneStep) {
  Document doc = MakeDocument();
  UndoStack stack;
  const DocumentState before = doc.state();
  Interaction drag(&doc, "Rotate bone_1");
  for (int i = 1; i <= 100; ++i) {
    drag.Update([i](DocumentState* s) { SetBoneAngle(s, 1, 0.5 * i); });
    EXPECT_EQ(doc.state().pose_override[1].y(), 0.5 * i);  // live preview
    EXPECT_FALSE(stack.CanUndo());                         // no entry while dragging
  }
  EXPECT_TRUE(drag.Commit(&stack));
  EXPECT_EQ(stack.Labels(), std::vector<std::string>{"Rotate bone_1"});
  EXPECT_EQ(doc.state().pose_override[1].y(), 50.0);
  stack.Undo(&doc);
  EXPECT_EQ(doc.state(), before);
}

TEST(Interaction, ZeroMovementMakesNoStepAndCancelRestores) {
  Document doc = MakeDocument();
  UndoStack stack;
  const DocumentState before = doc.state();
  Interaction still(&doc, "Rotate");
  still.Update([](DocumentState*) {});
  EXPECT_FALSE(still.Commit(&stack));
  EXPECT_FALSE(stack.CanUndo());
  Interaction back(&doc, "Rotate");
  back.Update([](DocumentState* s) { SetBoneAngle(s, 0, 10); });
  back.Update([](DocumentState* s) { s->pose_override.clear(); });  // dragged back to where it was
  EXPECT_FALSE(back.Commit(&stack));
  Interaction cancelled(&doc, "Rotate");
  cancelled.Update([](DocumentState* s) { SetBoneAngle(s, 2, 33); });
  cancelled.Cancel();
  EXPECT_EQ(doc.state(), before);
  EXPECT_FALSE(stack.CanUndo());
}

TEST(Interaction, TwoDragsAreTwoSteps) {
  Document doc = MakeDocument();
  UndoStack stack;
  Interaction first(&doc, "first");
  first.Update([](DocumentState* s) { SetBoneAngle(s, 0, 10); });
  first.Commit(&stack);
  const DocumentState middle = doc.state();
  Interaction second(&doc, "second");
  second.Update([](DocumentState* s) { SetBoneAngle(s, 1, 20); });
  second.Commit(&stack);
  EXPECT_EQ(stack.Labels().size(), 2u);
  stack.Undo(&doc);
  EXPECT_EQ(doc.state(), middle);
}

}  // namespace
}  // namespace marionette::edit
