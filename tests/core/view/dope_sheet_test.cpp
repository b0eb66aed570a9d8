#include "core/view/dope_sheet.h"

#include <gtest/gtest.h>

#include <vector>

namespace marionette::view {
namespace {

using edit::KeyRef;

animation::Track TrackOf(int bone, std::vector<double> times) {
  animation::Track track{bone, {}};
  for (const double t : times) track.keys.push_back({t, Vec3::Zero()});
  return track;
}

// Bone 2 keyed at 0 s and 0.5 s, bone 5 at 0.5 s and 1 s.
animation::Clip MakeClip() {
  animation::Clip clip;
  clip.tracks = {TrackOf(2, {0.0, 0.5}), TrackOf(5, {0.5, 1.0})};
  return clip;
}

TEST(DopeSheet, SummaryRowThenOneRowPerKeyedBone) {
  const DopeSheet sheet = BuildDopeSheet(MakeClip());
  EXPECT_EQ(sheet.row_bones, (std::vector<int>{kSummaryRowBone, 2, 5}));
  ASSERT_EQ(sheet.keys.size(), 7U);
  const std::vector<std::pair<int, double>> expected = {{0, 0.0}, {0, 0.5}, {0, 1.0}, {1, 0.0},
                                                        {1, 0.5}, {2, 0.5}, {2, 1.0}};
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(sheet.keys[i].row, expected[i].first) << i;
    EXPECT_DOUBLE_EQ(sheet.keys[i].time, expected[i].second) << i;
  }
}

TEST(DopeSheet, EmptyClipHasOnlyTheSummaryRow) {
  const DopeSheet sheet = BuildDopeSheet(animation::Clip{});
  EXPECT_EQ(sheet.row_bones, (std::vector<int>{kSummaryRowBone}));
  EXPECT_TRUE(sheet.keys.empty());
}

TEST(DopeSheet, NearlyEqualTimesShareOneSummaryDiamond) {
  animation::Clip clip;
  clip.tracks = {TrackOf(0, {0.5}), TrackOf(1, {0.5 + 1e-10}), TrackOf(2, {0.5 + 1e-3})};
  const DopeSheet sheet = BuildDopeSheet(clip);
  ASSERT_EQ(sheet.keys.size(), 5U);  // summary at 0.5 and 0.501, then three bone keys
  EXPECT_EQ(sheet.keys[2].row, 1);
  const std::vector<int> first = {0};
  EXPECT_EQ(KeysOfDiamonds(sheet, first), (std::vector<KeyRef>{{0, 0.5}, {1, 0.5 + 1e-10}}));
}

TEST(DopeSheet, DiamondsStandForTheirKeys) {
  const DopeSheet sheet = BuildDopeSheet(MakeClip());
  const std::vector<int> bone_key = {4};  // bone 2 at 0.5 s
  EXPECT_EQ(KeysOfDiamonds(sheet, bone_key), (std::vector<KeyRef>{{2, 0.5}}));
  const std::vector<int> summary = {1};  // every key at 0.5 s
  EXPECT_EQ(KeysOfDiamonds(sheet, summary), (std::vector<KeyRef>{{2, 0.5}, {5, 0.5}}));
  const std::vector<int> mixed = {6, 1, 4, 3};  // repeats once, sorted by bone then time
  EXPECT_EQ(KeysOfDiamonds(sheet, mixed),
            (std::vector<KeyRef>{{2, 0.0}, {2, 0.5}, {5, 0.5}, {5, 1.0}}));
  EXPECT_TRUE(KeysOfDiamonds(sheet, {}).empty());
}

TEST(DopeSheet, SummaryDiamondSelectedWhenAllItsKeysAre) {
  const DopeSheet sheet = BuildDopeSheet(MakeClip());
  const std::vector<KeyRef> one = {{2, 0.5}};
  EXPECT_EQ(SelectedDiamonds(sheet, one),
            (std::vector<bool>{false, false, false, false, true, false, false}));
  const std::vector<KeyRef> both = {{5, 0.5}, {2, 0.5}, {2, 0.0}};
  EXPECT_EQ(SelectedDiamonds(sheet, both),
            (std::vector<bool>{true, true, false, true, true, true, false}));
  const std::vector<KeyRef> unknown = {{3, 0.5}, {2, 0.25}};
  EXPECT_EQ(SelectedDiamonds(sheet, unknown), std::vector<bool>(7, false));
}

}  // namespace
}  // namespace marionette::view
