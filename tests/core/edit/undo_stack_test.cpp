#include "core/edit/undo_stack.h"

#include <gtest/gtest.h>

#include <random>

#include "core/edit/keyframe_edits.h"
#include "tests/support/rig_builders.h"

namespace marionette::edit {
namespace {

Document MakeDocument(int bones) {
  rig::Rig rig;
  rig.skeleton = testing::MakeChain(bones, 0.5);
  return Document(std::move(rig), DocumentState{}, "test.keys.json");
}

// One random edit of the kinds the editor makes, as a command.
std::unique_ptr<Command> RandomCommand(const Document& doc, std::mt19937* rng) {
  std::uniform_int_distribution<int> kind(0, 5), bone(0, doc.bone_count() - 1), frame(0, 48);
  std::uniform_real_distribution<double> angle(-90, 90);
  DocumentState after = doc.state();
  const std::vector<KeyRef> keys = AllKeys(after.clip);
  const auto some_key = [&]() {
    return keys[std::uniform_int_distribution<size_t>(0, keys.size() - 1)(*rng)];
  };
  switch (kind(*rng)) {
    case 0: {
      std::vector<Vec3> pose(static_cast<size_t>(doc.bone_count()),
                             Vec3(angle(*rng), angle(*rng), 0));
      const int b = bone(*rng);
      InsertKeys(&after, std::span<const int>(&b, 1), frame(*rng) / 24.0, pose);
      break;
    }
    case 1:
      if (!keys.empty()) {
        const KeyRef k = some_key();
        DeleteKeys(&after, std::span<const KeyRef>(&k, 1));
      }
      break;
    case 2:
      if (!keys.empty()) {
        const KeyRef k = some_key();
        MoveKeys(&after, std::span<const KeyRef>(&k, 1), frame(*rng) / 24.0 - 1.0, 24.0);
      }
      break;
    case 3:
      if (!keys.empty()) {
        const KeyRef k = some_key();
        SetInterpolation(&after, std::span<const KeyRef>(&k, 1), animation::Interpolation::kStep);
      }
      break;
    case 4:
      after.pose_override.assign(static_cast<size_t>(doc.bone_count()), Vec3(angle(*rng), 0, 0));
      break;
    default:
      after.handles = {{bone(*rng), (*rng)() % 2 == 0}};
      break;
  }
  return Command::FromStates("random edit", doc.state(), after);
}

TEST(UndoStack, TenThousandRandomCommandsUndoToTheStartAndRedoToTheEnd) {
  Document doc = MakeDocument(6);
  UndoStack stack(20000, size_t{1} << 30);
  const DocumentState initial = doc.state();
  std::mt19937 rng(99);
  int recorded = 0;
  for (int i = 0; i < 10000; ++i) recorded += stack.Execute(&doc, RandomCommand(doc, &rng));
  const DocumentState final_state = doc.state();
  ASSERT_GT(recorded, 8000);  // some random edits change nothing (no step)
  EXPECT_NE(final_state, initial);
  while (stack.Undo(&doc)) {
  }
  EXPECT_EQ(doc.state(), initial);
  while (stack.Redo(&doc)) {
  }
  EXPECT_EQ(doc.state(), final_state);
}

TEST(UndoStack, NullCommandRecordsNothingAndRedoTailIsDiscarded) {
  Document doc = MakeDocument(2);
  UndoStack stack;
  EXPECT_FALSE(stack.Execute(&doc, Command::FromStates("nothing", doc.state(), doc.state())));
  DocumentState a = doc.state();
  a.handles = {{1, false}};
  EXPECT_TRUE(stack.Execute(&doc, Command::FromStates("add handle", doc.state(), a)));
  DocumentState b = doc.state();
  b.handles = {{1, true}};
  EXPECT_TRUE(stack.Execute(&doc, Command::FromStates("pin handle", doc.state(), b)));
  EXPECT_TRUE(stack.Undo(&doc));
  EXPECT_EQ(doc.state(), a);
  DocumentState c = doc.state();
  c.handles = {};
  EXPECT_TRUE(stack.Execute(&doc, Command::FromStates("remove handle", doc.state(), c)));
  EXPECT_FALSE(stack.CanRedo());
  EXPECT_EQ(stack.Labels(), (std::vector<std::string>{"add handle", "remove handle"}));
}

TEST(UndoStack, DirtyFlagFollowsTheSavedPosition) {
  Document doc = MakeDocument(2);
  UndoStack stack;
  EXPECT_FALSE(stack.IsDirty());
  DocumentState a = doc.state();
  a.handles = {{0, false}};
  stack.Execute(&doc, Command::FromStates("a", doc.state(), a));
  EXPECT_TRUE(stack.IsDirty());
  stack.MarkSaved();
  EXPECT_FALSE(stack.IsDirty());
  stack.Undo(&doc);
  EXPECT_TRUE(stack.IsDirty());
  stack.Redo(&doc);
  EXPECT_FALSE(stack.IsDirty());
  stack.Undo(&doc);
  DocumentState b = doc.state();
  b.handles = {{1, true}};
  stack.Execute(&doc, Command::FromStates("b", doc.state(), b));  // the saved state is gone
  EXPECT_TRUE(stack.IsDirty());
  stack.Undo(&doc);
  EXPECT_TRUE(stack.IsDirty());
}

TEST(UndoStack, HistoryIsBoundedInStepsAndBytes) {
  Document doc = MakeDocument(4);
  UndoStack stack(50, size_t{1} << 30);
  std::mt19937 rng(5);
  int recorded = 0;
  for (int i = 0; i < 500; ++i) recorded += stack.Execute(&doc, RandomCommand(doc, &rng));
  ASSERT_GT(recorded, 50);  // more steps than the history keeps
  // The step bound is the binding one: exactly the last 50 steps are kept, all applied.
  EXPECT_EQ(stack.Labels().size(), 50u);
  EXPECT_EQ(stack.AppliedCount(), 50u);
  int undone = 0;
  while (stack.Undo(&doc)) ++undone;
  EXPECT_EQ(undone, 50);
  EXPECT_EQ(stack.AppliedCount(), 0u);
  EXPECT_TRUE(stack.CanRedo());
  EXPECT_EQ(stack.Labels().size(), 50u);  // undoing drops nothing
  UndoStack small(100000, 4096);
  int small_recorded = 0;
  for (int i = 0; i < 500; ++i) small_recorded += small.Execute(&doc, RandomCommand(doc, &rng));
  EXPECT_LE(small.ByteSize(), 4096u + 2048u);  // at most one command over the cap
  // The newest step always stays (it can be undone); with more than one kept, the cap holds
  // exactly. Here the byte bound is the binding one: far fewer steps than were recorded remain
  // (7 of the 4-bone document's steps fit in 4096 bytes).
  EXPECT_FALSE(small.Labels().empty());
  EXPECT_TRUE(small.CanUndo());
  EXPECT_GT(small.ByteSize(), 0u);
  if (small.Labels().size() > 1) {
    EXPECT_LE(small.ByteSize(), 4096u);
  }
  EXPECT_EQ(small.AppliedCount(), small.Labels().size());
  EXPECT_GT(small_recorded, 100);
  EXPECT_LT(small.Labels().size(), 50u);
}

}  // namespace
}  // namespace marionette::edit
