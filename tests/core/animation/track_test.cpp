#include "core/animation/track.h"

#include <gtest/gtest.h>

namespace marionette::animation {
namespace {

// Bone 0 keyed at 0, 1 and 2 s; bone 1 at 0.5 and 1.5 s.
Clip TwoTracks() {
  Clip clip;
  clip.tracks.push_back({0, {{0.0}, {1.0}, {2.0}}});
  clip.tracks.push_back({1, {{0.5}, {1.5}}});
  return clip;
}

TEST(Track, StartEndAndCountOverAllTracks) {
  const Clip clip = TwoTracks();
  EXPECT_EQ(clip.StartTime(), 0.0);
  EXPECT_EQ(clip.EndTime(), 2.0);
  EXPECT_EQ(clip.KeyCount(), 5);
  EXPECT_EQ(clip.FindTrack(1), &clip.tracks[1]);
  EXPECT_EQ(clip.FindTrack(2), nullptr);
}

TEST(Track, NextAndPreviousKeyTimesLookAcrossTracks) {
  const Clip clip = TwoTracks();
  EXPECT_EQ(NextKeyTime(clip, 0.0), 0.5);
  EXPECT_EQ(NextKeyTime(clip, 0.7), 1.0);
  EXPECT_EQ(PreviousKeyTime(clip, 1.2), 1.0);
  EXPECT_EQ(PreviousKeyTime(clip, 1.0), 0.5);
  EXPECT_EQ(NextKeyTime(clip, 2.0), std::nullopt);
  EXPECT_EQ(PreviousKeyTime(clip, 0.0), std::nullopt);
  EXPECT_EQ(NextKeyTime(Clip(), 0.0), std::nullopt);
}

// Translation and scale keys count for the clip's span and for the jumps to keys.
TEST(Track, TranslationAndScaleKeysCountAsKeyTimes) {
  Clip clip = TwoTracks();
  clip.translations.push_back({2, {{-0.5}, {0.7}}});
  clip.scales.push_back({0, {{2.5}}});
  EXPECT_EQ(clip.StartTime(), -0.5);
  EXPECT_EQ(clip.EndTime(), 2.5);
  EXPECT_EQ(clip.KeyCount(), 5);  // the rotation tracks' keys
  EXPECT_EQ(NextKeyTime(clip, 0.5), 0.7);
  EXPECT_EQ(PreviousKeyTime(clip, 0.0), -0.5);
  EXPECT_EQ(NextKeyTime(clip, 2.0), 2.5);
  EXPECT_EQ(clip.FindTranslation(2), &clip.translations[0]);
  EXPECT_EQ(clip.FindScale(0), &clip.scales[0]);
  EXPECT_EQ(clip.FindScale(2), nullptr);
}

TEST(Track, KeysWithinHalfAMicrosecondAreAtTheTime) {
  const Clip clip = TwoTracks();
  EXPECT_EQ(NextKeyTime(clip, 1.0 - 0.4e-6), 1.5);
  EXPECT_EQ(NextKeyTime(clip, 1.0 - 0.6e-6), 1.0);
  EXPECT_EQ(PreviousKeyTime(clip, 1.0 + 0.4e-6), 0.5);
  EXPECT_EQ(PreviousKeyTime(clip, 1.0 + 0.6e-6), 1.0);
}

}  // namespace
}  // namespace marionette::animation
