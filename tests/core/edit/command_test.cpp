// Command: the difference of two document states, applied and reverted exactly.
#include "core/edit/command.h"

#include <gtest/gtest.h>

namespace marionette::edit {
namespace {

DocumentState TwoTracks() {
  DocumentState state;
  state.range = {.fps = 24.0, .start_frame = 0, .end_frame = 48};
  state.clip.name = "walk";
  state.clip.tracks.push_back({.bone = 0, .keys = {{.time = 0, .xzx = Vec3(1, 2, 3)}}});
  state.clip.tracks.push_back({.bone = 2, .keys = {{.time = 0.5, .xzx = Vec3(0, 45, 0)}}});
  state.handles.push_back({.bone = 2, .pinned = false, .chain = 0, .position_only = false});
  return state;
}

TEST(Command, EqualStatesGiveNoCommand) {
  EXPECT_EQ(Command::FromStates("Nothing", TwoTracks(), TwoTracks()), nullptr);
}

TEST(Command, ApplyGivesTheAfterStateAndRevertTheBeforeStateExactly) {
  const DocumentState before = TwoTracks();
  DocumentState after = before;
  after.clip.tracks[1].keys[0].xzx = Vec3(0, 50, 0);                  // a key moved
  after.clip.tracks.push_back({.bone = 3, .keys = {{.time = 1.0}}});  // a track added
  after.clip.tracks.erase(after.clip.tracks.begin());                 // a track removed
  after.range.end_frame = 72;
  after.handles[0].pinned = true;
  after.pose_override = {Vec3::Zero(), Vec3::Zero(), Vec3(0, 10, 0), Vec3::Zero()};
  after.clip.name = "run";
  const std::unique_ptr<Command> command = Command::FromStates("Edit", before, after);
  ASSERT_NE(command, nullptr);
  EXPECT_EQ(command->label(), "Edit");
  DocumentState state = before;
  command->Apply(&state);
  EXPECT_EQ(state.range, after.range);
  EXPECT_EQ(state.handles, after.handles);
  EXPECT_EQ(state.pose_override, after.pose_override);
  EXPECT_EQ(state.clip.name, "run");
  ASSERT_EQ(state.clip.tracks.size(), 2u);
  EXPECT_NE(state.clip.FindTrack(3), nullptr);
  EXPECT_EQ(state.clip.FindTrack(0), nullptr);
  EXPECT_EQ(state.clip.FindTrack(2)->keys[0].xzx, Vec3(0, 50, 0));
  command->Revert(&state);
  EXPECT_EQ(state, before);
  command->Apply(&state);
  command->Revert(&state);
  EXPECT_EQ(state, before);  // again: applying and reverting do not drift
}

// A command holds only what changed: one key on a long clip costs about one track, not the clip.
TEST(Command, HoldsOnlyTheChangedParts) {
  DocumentState before;
  for (int bone = 0; bone < 50; ++bone) {
    animation::Track track{.bone = bone, .keys = {}};
    for (int k = 0; k < 100; ++k) track.keys.push_back({.time = k / 24.0});
    before.clip.tracks.push_back(track);
  }
  DocumentState after = before;
  after.clip.tracks[7].keys[3].xzx = Vec3(0, 1, 0);
  const std::unique_ptr<Command> one = Command::FromStates("Key", before, after);
  ASSERT_NE(one, nullptr);
  const size_t key_bytes = sizeof(animation::Key);
  EXPECT_GE(one->ByteSize(), 2 * 100 * key_bytes);  // the track before and after
  EXPECT_LT(one->ByteSize(), 4 * 100 * key_bytes);  // and not the other 49
  DocumentState state = before;
  one->Apply(&state);
  EXPECT_EQ(state, after);
}

}  // namespace
}  // namespace marionette::edit
