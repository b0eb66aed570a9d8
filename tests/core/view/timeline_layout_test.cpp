#include "core/view/timeline_layout.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace marionette::view {
namespace {

// 24 fps; the time area starts at x = 100 px and is 500 px wide; frame 0 at its left edge,
// 10 px per frame: frame f is at x = 100 + 10 f.
TimelineLayout MakeLayout() { return TimelineLayout(24.0, 100.0, 500.0, 0.0, 10.0); }

TEST(TimelineLayout, FrameToXAndBack) {
  const TimelineLayout layout = MakeLayout();
  EXPECT_DOUBLE_EQ(layout.FrameToX(0), 100.0);
  EXPECT_DOUBLE_EQ(layout.FrameToX(12), 220.0);
  EXPECT_DOUBLE_EQ(layout.FrameToX(-2), 80.0);
  EXPECT_DOUBLE_EQ(layout.XToFrame(225.0), 12.5);
  EXPECT_DOUBLE_EQ(layout.XToFrame(100.0), 0.0);
  EXPECT_DOUBLE_EQ(layout.RightFrame(), 50.0);
  for (const double frame : {-3.25, 0.0, 7.5, 48.0}) {
    EXPECT_DOUBLE_EQ(layout.XToFrame(layout.FrameToX(frame)), frame);
  }
}

TEST(TimelineLayout, SecondsToXAndBack) {
  const TimelineLayout layout = MakeLayout();
  EXPECT_DOUBLE_EQ(layout.TimeToX(0.5), 220.0);  // frame 12
  EXPECT_DOUBLE_EQ(layout.TimeToX(2.0), 580.0);  // frame 48
  EXPECT_DOUBLE_EQ(layout.XToTime(220.0), 0.5);
  EXPECT_DOUBLE_EQ(layout.PixelsToSeconds(240.0), 1.0);  // 24 frames
  EXPECT_DOUBLE_EQ(layout.PixelsToSeconds(-5.0), -0.5 / 24.0);
}

TEST(TimelineLayout, NearestFrameRoundsHalfFramesUp) {
  const TimelineLayout layout = MakeLayout();
  EXPECT_EQ(layout.XToNearestFrame(220.0), 12);
  EXPECT_EQ(layout.XToNearestFrame(224.9), 12);  // frame 12.49
  EXPECT_EQ(layout.XToNearestFrame(225.0), 13);  // frame 12.5: the later frame
  EXPECT_EQ(layout.XToNearestFrame(214.9), 11);  // frame 11.49
  EXPECT_EQ(layout.XToNearestFrame(215.0), 12);  // frame 11.5
  // Left of frame 0, half frames still go to the later frame.
  EXPECT_EQ(layout.XToNearestFrame(75.0), -2);  // frame -2.5
  EXPECT_EQ(layout.XToNearestFrame(74.9), -3);  // frame -2.51
}

TEST(TimelineLayout, ZoomKeepsTheFrameUnderTheMouse) {
  TimelineLayout layout = MakeLayout();
  layout.ZoomAround(300.0, 2.0);  // frame 20 under x = 300
  EXPECT_DOUBLE_EQ(layout.pixels_per_frame(), 20.0);
  EXPECT_DOUBLE_EQ(layout.left_frame(), 10.0);  // 20 - 200 px / 20 px
  EXPECT_DOUBLE_EQ(layout.FrameToX(20), 300.0);
  layout.ZoomAround(300.0, 0.25);
  EXPECT_DOUBLE_EQ(layout.pixels_per_frame(), 5.0);
  EXPECT_DOUBLE_EQ(layout.left_frame(), -20.0);  // 20 - 200 px / 5 px
}

TEST(TimelineLayout, ZoomIsClampedToItsLimits) {
  TimelineLayout layout = MakeLayout();
  layout.ZoomAround(100.0, 1e6);
  EXPECT_DOUBLE_EQ(layout.pixels_per_frame(), TimelineLayout::kMaxPixelsPerFrame);
  EXPECT_DOUBLE_EQ(layout.left_frame(), 0.0);  // the frame at x = 100 stays
  layout.ZoomAround(100.0, 1e-9);
  EXPECT_DOUBLE_EQ(layout.pixels_per_frame(), TimelineLayout::kMinPixelsPerFrame);
  EXPECT_DOUBLE_EQ(TimelineLayout(24, 0, 100, 0, 1e4).pixels_per_frame(),
                   TimelineLayout::kMaxPixelsPerFrame);
}

TEST(TimelineLayout, PanAndFit) {
  TimelineLayout layout = MakeLayout();
  layout.Pan(50.0);  // 5 frames at 10 px per frame
  EXPECT_DOUBLE_EQ(layout.left_frame(), 5.0);
  layout.Fit(0, 48, 1);  // 50 frames across 500 px
  EXPECT_DOUBLE_EQ(layout.pixels_per_frame(), 10.0);
  EXPECT_DOUBLE_EQ(layout.left_frame(), -1.0);
  EXPECT_DOUBLE_EQ(layout.FrameToX(48), 590.0);
}

TEST(TimelineLayout, RowsFromY) {
  TimelineLayout layout = MakeLayout();
  layout.SetRows(40.0, 20.0, 0);
  EXPECT_DOUBLE_EQ(layout.RowTop(1), 60.0);
  EXPECT_DOUBLE_EQ(layout.RowCenterY(0), 50.0);
  EXPECT_DOUBLE_EQ(layout.RowCenterY(2), 90.0);
  EXPECT_EQ(layout.YToRow(40.0), 0);
  EXPECT_EQ(layout.YToRow(59.9), 0);
  EXPECT_EQ(layout.YToRow(60.0), 1);
  EXPECT_EQ(layout.YToRow(39.0), -1);
  layout.SetRows(40.0, 20.0, 3);  // scrolled by three rows
  EXPECT_DOUBLE_EQ(layout.RowTop(3), 40.0);
  EXPECT_EQ(layout.YToRow(45.0), 3);
  EXPECT_DOUBLE_EQ(layout.RowCenterY(1), 10.0);  // above the sheet's top
}

// Rows from y = 40, 20 px high: row r has its centre at y = 50 + 20 r.
TimelineLayout MakeLayoutWithRows() {
  TimelineLayout layout = MakeLayout();
  layout.SetRows(40.0, 20.0, 0);
  layout.SetKeyRadius(5.0);
  return layout;
}

TEST(TimelineLayout, KeyHitInsideItsDiamondOnly) {
  const TimelineLayout layout = MakeLayoutWithRows();
  const std::vector<DopeKey> keys = {{1, 0.5}};  // centre (220, 70)
  EXPECT_EQ(layout.KeyAt(keys, {220, 70}), 0);
  EXPECT_EQ(layout.KeyAt(keys, {225, 70}), 0);   // on the right corner
  EXPECT_EQ(layout.KeyAt(keys, {226, 70}), -1);  // 1 px outside
  EXPECT_EQ(layout.KeyAt(keys, {214, 70}), -1);
  EXPECT_EQ(layout.KeyAt(keys, {220, 75}), 0);  // bottom corner
  EXPECT_EQ(layout.KeyAt(keys, {220, 76}), -1);
  EXPECT_EQ(layout.KeyAt(keys, {220, 64}), -1);
  EXPECT_EQ(layout.KeyAt(keys, {222, 72}), 0);   // 2 + 2 px: inside the diamond
  EXPECT_EQ(layout.KeyAt(keys, {223, 73}), -1);  // 3 + 3 px: inside its box, outside the diamond
  EXPECT_EQ(layout.KeyAt(keys, {220, 50}), -1);  // the row above
  EXPECT_EQ(layout.KeyAt({}, {220, 70}), -1);
}

TEST(TimelineLayout, OverlappingDiamondsPickTheNearest) {
  TimelineLayout layout = MakeLayoutWithRows();
  const std::vector<DopeKey> keys = {{0, 12.0 / 24}, {0, 13.0 / 24}};  // x = 220 and 230
  EXPECT_EQ(layout.KeyAt(keys, {224, 50}), 0);
  EXPECT_EQ(layout.KeyAt(keys, {225, 50}), 0);  // where the two diamonds touch: the first
  EXPECT_EQ(layout.KeyAt(keys, {226, 50}), 1);
  layout.SetKeyRadius(8.0);
  EXPECT_EQ(layout.KeyAt(keys, {224, 50}), 0);  // 4 px from the first, 6 px from the second
  EXPECT_EQ(layout.KeyAt(keys, {226, 50}), 1);
}

TEST(TimelineLayout, BoxSelectionAcrossRows) {
  const TimelineLayout layout = MakeLayoutWithRows();
  const std::vector<DopeKey> keys = {
      {0, 0.25},  // (160, 50)
      {1, 0.5},   // (220, 70)
      {2, 0.5},   // (220, 90)
      {2, 1.0},   // (340, 90)
      {3, 0.5},   // (220, 110)
  };
  // Corners in any order.
  EXPECT_EQ(layout.KeysInRect(keys, {{230, 95}, {150, 45}}), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(layout.KeysInRect(keys, {{150, 45}, {230, 95}}), (std::vector<int>{0, 1, 2}));
  // Edges included: a zero-width box through the centres of rows 1 and 2.
  EXPECT_EQ(layout.KeysInRect(keys, {{220, 70}, {220, 90}}), (std::vector<int>{1, 2}));
  // All rows, later times only.
  EXPECT_EQ(layout.KeysInRect(keys, {{221, 0}, {600, 200}}), (std::vector<int>{3}));
  // A box touching a diamond but not its centre selects nothing.
  EXPECT_TRUE(layout.KeysInRect(keys, {{222, 60}, {300, 80}}).empty());
}

TEST(TimelineLayout, BoxSelectionFollowsRowScrolling) {
  TimelineLayout layout = MakeLayoutWithRows();
  layout.SetRows(40.0, 20.0, 2);  // row 2 now at the top: centre y = 50
  const std::vector<DopeKey> keys = {{1, 0.5}, {2, 0.5}, {3, 0.5}};
  EXPECT_EQ(layout.KeysInRect(keys, {{200, 45}, {240, 55}}), (std::vector<int>{1}));
}

TEST(TimelineLayout, TickSpacingAdaptsToTheZoom) {
  // Labels need 40 px.
  EXPECT_EQ(TimelineLayout(24, 0, 500, 0, 200.0).TickStep(40), 1);
  EXPECT_EQ(TimelineLayout(24, 0, 500, 0, 40.0).TickStep(40), 1);  // exactly 40 px apart
  EXPECT_EQ(TimelineLayout(24, 0, 500, 0, 39.0).TickStep(40), 2);
  EXPECT_EQ(TimelineLayout(24, 0, 500, 0, 20.0).TickStep(40), 2);
  EXPECT_EQ(TimelineLayout(24, 0, 500, 0, 10.0).TickStep(40), 5);  // 20 px for 2: too close
  EXPECT_EQ(TimelineLayout(24, 0, 500, 0, 5.0).TickStep(40), 10);
  EXPECT_EQ(TimelineLayout(24, 0, 500, 0, 1.0).TickStep(40), 50);
  EXPECT_EQ(TimelineLayout(24, 0, 500, 0, 0.3).TickStep(40), 200);  // 100 frames are 30 px
  EXPECT_EQ(TimelineLayout(24, 0, 500, 0, 0.05).TickStep(40), 1000);
  // Wider labels need a coarser step at the same zoom.
  EXPECT_EQ(TimelineLayout(24, 0, 500, 0, 10.0).TickStep(60), 10);
}

TEST(TimelineLayout, LabelledTicksNeverOverlap) {
  constexpr double kLabel = 32.0;  // px
  for (double ppf = TimelineLayout::kMinPixelsPerFrame; ppf <= TimelineLayout::kMaxPixelsPerFrame;
       ppf *= 1.37) {
    const TimelineLayout layout(30, 0, 800, 0, ppf);
    const int step = layout.TickStep(kLabel);
    EXPECT_GE(step * ppf, kLabel) << ppf;
    // And it is the finest that fits: the step before it in 1, 2, 5, 10, ... is too close.
    if (step > 1) {
      const int mantissa = std::to_string(step)[0] - '0';
      const double previous = mantissa == 5 ? step * 0.4 : step * 0.5;
      EXPECT_LT(previous * ppf, kLabel) << ppf;
    }
  }
}

TEST(TimelineLayout, MinorTicksDivideTheLabelledStep) {
  EXPECT_EQ(MinorTickStep(1), 1);
  EXPECT_EQ(MinorTickStep(2), 1);
  EXPECT_EQ(MinorTickStep(5), 1);
  EXPECT_EQ(MinorTickStep(10), 2);
  EXPECT_EQ(MinorTickStep(20), 5);
  EXPECT_EQ(MinorTickStep(50), 10);
  EXPECT_EQ(MinorTickStep(100), 20);
  EXPECT_EQ(MinorTickStep(200), 50);
  EXPECT_EQ(MinorTickStep(5000), 1000);
}

}  // namespace
}  // namespace marionette::view
