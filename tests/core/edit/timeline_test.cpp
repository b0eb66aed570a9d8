#include "core/edit/timeline.h"

#include <gtest/gtest.h>

namespace marionette::edit {
namespace {

const animation::TimeRange kRange{24.0, 0, 48};  // 0 s to 2 s

TEST(Timeline, FramesAndSeconds) {
  EXPECT_DOUBLE_EQ(FrameToSeconds(12, 24), 0.5);
  EXPECT_EQ(SecondsToNearestFrame(0.52, 24), 12);  // 12.48 frames
  EXPECT_EQ(SecondsToNearestFrame(0.53, 24), 13);  // 12.72 frames
  EXPECT_EQ(SecondsToNearestFrame(1.0, 30), 30);
}

TEST(Timeline, AdvanceByElapsedTimeLoopsOrClamps) {
  Timeline t;
  EXPECT_FALSE(t.Advance(0.1, kRange));  // paused: nothing moves
  t.Play();
  EXPECT_TRUE(t.Advance(0.25, kRange));
  EXPECT_DOUBLE_EQ(t.playhead(), 0.25);
  t.Advance(2.0, kRange);  // 2.25 s wraps to 0.25 s
  EXPECT_NEAR(t.playhead(), 0.25, 1e-12);
  EXPECT_TRUE(t.playing());
  t.SetLooping(false);
  t.Advance(5.0, kRange);
  EXPECT_DOUBLE_EQ(t.playhead(), 2.0);
  EXPECT_FALSE(t.playing());  // clamp stops at the end
}

TEST(Timeline, StepAndJump) {
  Timeline t;
  t.SetPlayhead(0.51, kRange);  // nearest frame 12
  t.StepFrames(1, kRange);
  EXPECT_DOUBLE_EQ(t.playhead(), 13.0 / 24.0);
  t.StepFrames(-100, kRange);
  EXPECT_DOUBLE_EQ(t.playhead(), 0.0);
  t.JumpToEnd(kRange);
  EXPECT_DOUBLE_EQ(t.playhead(), 2.0);
  t.StepFrames(1, kRange);
  EXPECT_DOUBLE_EQ(t.playhead(), 2.0);
  t.JumpToStart(kRange);
  EXPECT_EQ(t.CurrentFrame(kRange), 0);
  t.SetPlayhead(-3, kRange);
  EXPECT_DOUBLE_EQ(t.playhead(), 0.0);
}

TEST(Timeline, NextAndPreviousKeyOverAllTracks) {
  animation::Clip clip;
  clip.tracks = {{0, {{0.5, Vec3::Zero()}, {1.5, Vec3::Zero()}}}, {2, {{1.0, Vec3::Zero()}}}};
  Timeline t;
  EXPECT_TRUE(t.JumpToNextKey(clip, kRange));
  EXPECT_DOUBLE_EQ(t.playhead(), 0.5);
  EXPECT_TRUE(t.JumpToNextKey(clip, kRange));
  EXPECT_DOUBLE_EQ(t.playhead(), 1.0);
  EXPECT_TRUE(t.JumpToNextKey(clip, kRange));
  EXPECT_DOUBLE_EQ(t.playhead(), 1.5);
  EXPECT_FALSE(t.JumpToNextKey(clip, kRange));
  EXPECT_TRUE(t.JumpToPreviousKey(clip, kRange));
  EXPECT_DOUBLE_EQ(t.playhead(), 1.0);
  t.SetPlayhead(0.2, kRange);
  EXPECT_FALSE(t.JumpToPreviousKey(clip, kRange));
}

}  // namespace
}  // namespace marionette::edit
