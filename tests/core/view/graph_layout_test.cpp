#include "core/view/graph_layout.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace marionette::view {
namespace {

using animation::Clip;
using animation::CurvePoint;
using animation::GraphPart;
using animation::GraphPoint;
using animation::HandleType;
using animation::Interpolation;
using animation::Key;
using animation::Track;

// A 100 x 50 px area at (10, 20) showing [0, 2] s and [-10, 10] degrees: time t is at
// x = 10 + 50 t, value v at y = 45 - 2.5 v.
GraphLayout MakeLayout() { return GraphLayout(10, 20, 100, 50, 0, 2, -10, 10); }

TEST(GraphLayout, MapsShownPointsToTheScreenAndBack) {
  const GraphLayout layout = MakeLayout();
  EXPECT_DOUBLE_EQ(layout.TimeToX(0.0), 10.0);
  EXPECT_DOUBLE_EQ(layout.TimeToX(1.0), 60.0);
  EXPECT_DOUBLE_EQ(layout.TimeToX(2.0), 110.0);
  EXPECT_DOUBLE_EQ(layout.TimeToX(-0.5), -15.0);
  EXPECT_DOUBLE_EQ(layout.ValueToY(10.0), 20.0);  // the top edge
  EXPECT_DOUBLE_EQ(layout.ValueToY(-10.0), 70.0);
  EXPECT_DOUBLE_EQ(layout.ValueToY(0.0), 45.0);
  EXPECT_DOUBLE_EQ(layout.XToTime(35.0), 0.5);
  EXPECT_DOUBLE_EQ(layout.YToValue(32.5), 5.0);
  const ScreenPoint p = layout.ToScreen({1.5, -4.0});
  EXPECT_DOUBLE_EQ(p.x, 85.0);
  EXPECT_DOUBLE_EQ(p.y, 55.0);
  for (const CurvePoint c : {CurvePoint{0.3, 7.25}, CurvePoint{-1.0, 42.0}, CurvePoint{2, -10}}) {
    const CurvePoint back = layout.ToShown(layout.ToScreen(c));
    EXPECT_NEAR(back.time, c.time, 1e-12);
    EXPECT_NEAR(back.value, c.value, 1e-12);
  }
}

TEST(GraphLayout, PixelDistancesForDrags) {
  const GraphLayout layout = MakeLayout();
  EXPECT_DOUBLE_EQ(layout.PixelsToSeconds(25.0), 0.5);
  EXPECT_DOUBLE_EQ(layout.PixelsToSeconds(-2.0), -0.04);
  EXPECT_DOUBLE_EQ(layout.PixelsToValue(5.0), -2.0);  // down: smaller values
  EXPECT_DOUBLE_EQ(layout.PixelsToValue(-2.5), 1.0);
}

TEST(GraphLayout, ZoomKeepsThePointUnderTheMouse) {
  GraphLayout layout = MakeLayout();
  layout.ZoomAround({60, 45}, 2.0, 1.0);  // (1 s, 0) under the mouse: half the time span
  EXPECT_DOUBLE_EQ(layout.t_min(), 0.5);
  EXPECT_DOUBLE_EQ(layout.t_max(), 1.5);
  EXPECT_DOUBLE_EQ(layout.v_min(), -10.0);
  EXPECT_DOUBLE_EQ(layout.v_max(), 10.0);

  layout = MakeLayout();
  layout.ZoomAround({35, 20}, 1.0, 0.5);  // (0.5 s, 10) at the top edge: twice the values
  EXPECT_DOUBLE_EQ(layout.t_min(), 0.0);
  EXPECT_DOUBLE_EQ(layout.t_max(), 2.0);
  EXPECT_DOUBLE_EQ(layout.v_max(), 10.0);
  EXPECT_DOUBLE_EQ(layout.v_min(), -30.0);
  EXPECT_DOUBLE_EQ(layout.ValueToY(-10.0), 45.0);
}

TEST(GraphLayout, ZoomIsClampedToItsLimits) {
  GraphLayout layout = MakeLayout();
  layout.ZoomAround({60, 45}, 1e12, 1e-12);
  EXPECT_NEAR(layout.t_max() - layout.t_min(), GraphLayout::kMinSpan, 1e-15);
  EXPECT_NEAR(layout.t_min(), 1.0 - 0.5e-6, 1e-15);
  EXPECT_DOUBLE_EQ(layout.v_max() - layout.v_min(), GraphLayout::kMaxSpan);
  EXPECT_DOUBLE_EQ(layout.v_max(), 0.5e9);
  EXPECT_NEAR(layout.TimeToX(1.0), 60.0, 1e-6);
}

TEST(GraphLayout, PanMovesTheView) {
  GraphLayout layout = MakeLayout();
  layout.Pan(25.0, 0.0);  // half a second later
  EXPECT_DOUBLE_EQ(layout.t_min(), 0.5);
  EXPECT_DOUBLE_EQ(layout.t_max(), 2.5);
  layout.Pan(0.0, -5.0);  // up: 2 degrees larger values come into view
  EXPECT_DOUBLE_EQ(layout.v_min(), -8.0);
  EXPECT_DOUBLE_EQ(layout.v_max(), 12.0);
  EXPECT_DOUBLE_EQ(layout.ValueToY(2.0), 45.0);
}

TEST(GraphLayout, SetScreenAreaKeepsTheShownSpans) {
  GraphLayout layout = MakeLayout();
  layout.SetScreenArea(0, 0, 200, 100);
  EXPECT_DOUBLE_EQ(layout.TimeToX(1.0), 100.0);
  EXPECT_DOUBLE_EQ(layout.ValueToY(10.0), 0.0);
  EXPECT_DOUBLE_EQ(layout.ValueToY(-5.0), 75.0);
}

TEST(GraphLayout, ACollapsedAreaCountsAsOnePixel) {
  GraphLayout layout = MakeLayout();
  layout.SetScreenArea(10, 20, 0, -3);
  EXPECT_DOUBLE_EQ(layout.width(), 1.0);
  EXPECT_DOUBLE_EQ(layout.height(), 1.0);
  EXPECT_DOUBLE_EQ(layout.TimeToX(2.0), 11.0);
  EXPECT_DOUBLE_EQ(layout.ValueToY(-10.0), 21.0);
  const std::vector<CurvePoint> points = {{0, 0}, {1, 1}};
  layout = GraphLayout::FramedOn(points, {{5, 5}, {5, 5}}, 10.0);  // margins: a quarter pixel
  EXPECT_DOUBLE_EQ(layout.t_min(), -0.5);
  EXPECT_DOUBLE_EQ(layout.t_max(), 1.5);
  EXPECT_DOUBLE_EQ(layout.TimeToX(0.0), 5.25);
  EXPECT_DOUBLE_EQ(layout.ValueToY(1.0), 5.25);
}

TEST(GraphLayout, FramedOnFitsThePointsWithTheMargin) {
  const std::vector<CurvePoint> points = {{0.5, -5}, {1.0, 0}, {1.5, 15}};
  // Corners given bottom-right first: the area is still (10, 20), 100 x 50 px. 80 px for 1 s,
  // 30 px for 20 degrees.
  const GraphLayout layout = GraphLayout::FramedOn(points, {{110, 70}, {10, 20}}, 10.0);
  EXPECT_DOUBLE_EQ(layout.x0(), 10.0);
  EXPECT_DOUBLE_EQ(layout.y0(), 20.0);
  EXPECT_DOUBLE_EQ(layout.width(), 100.0);
  EXPECT_DOUBLE_EQ(layout.height(), 50.0);
  EXPECT_DOUBLE_EQ(layout.t_min(), 0.375);  // 10 px of 1/80 s
  EXPECT_DOUBLE_EQ(layout.t_max(), 1.625);
  EXPECT_DOUBLE_EQ(layout.v_min(), -5.0 - 20.0 / 3);  // 10 px of 2/3 degree
  EXPECT_DOUBLE_EQ(layout.v_max(), 15.0 + 20.0 / 3);
  EXPECT_DOUBLE_EQ(layout.TimeToX(0.5), 20.0);
  EXPECT_DOUBLE_EQ(layout.TimeToX(1.5), 100.0);
  EXPECT_DOUBLE_EQ(layout.ValueToY(15.0), 30.0);
  EXPECT_DOUBLE_EQ(layout.ValueToY(-5.0), 60.0);
}

TEST(GraphLayout, FramedOnGivesAPointOrAFlatSetASpan) {
  const ScreenRect rect{{10, 20}, {110, 70}};
  const std::vector<CurvePoint> one = {{1.0, 3.0}};
  GraphLayout layout = GraphLayout::FramedOn(one, rect, 10.0);  // [0.5, 1.5] s, [2, 4] degrees
  EXPECT_DOUBLE_EQ(layout.TimeToX(1.0), 60.0);
  EXPECT_DOUBLE_EQ(layout.ValueToY(3.0), 45.0);
  EXPECT_DOUBLE_EQ(layout.TimeToX(0.5), 20.0);
  EXPECT_DOUBLE_EQ(layout.ValueToY(4.0), 30.0);
  EXPECT_DOUBLE_EQ(layout.ValueToY(2.0), 60.0);

  const std::vector<CurvePoint> flat = {{0.0, 3.0}, {2.0, 3.0}};
  layout = GraphLayout::FramedOn(flat, rect, 0.0);
  EXPECT_DOUBLE_EQ(layout.t_min(), 0.0);
  EXPECT_DOUBLE_EQ(layout.t_max(), 2.0);
  EXPECT_DOUBLE_EQ(layout.v_min(), 2.0);
  EXPECT_DOUBLE_EQ(layout.v_max(), 4.0);

  layout = GraphLayout::FramedOn({}, rect, 0.0);  // nothing: as the point (0, 0)
  EXPECT_DOUBLE_EQ(layout.t_min(), -0.5);
  EXPECT_DOUBLE_EQ(layout.t_max(), 0.5);
  EXPECT_DOUBLE_EQ(layout.v_min(), -1.0);
  EXPECT_DOUBLE_EQ(layout.v_max(), 1.0);
}

TEST(GraphLayout, FramedOnLimitsTheMarginToAQuarter) {
  const std::vector<CurvePoint> points = {{0, 0}, {1, 1}};
  // 40 px asked: 25 px left and right (a quarter of 100), 12.5 px top and bottom.
  const GraphLayout layout = GraphLayout::FramedOn(points, {{10, 20}, {110, 70}}, 40.0);
  EXPECT_DOUBLE_EQ(layout.TimeToX(0.0), 35.0);
  EXPECT_DOUBLE_EQ(layout.TimeToX(1.0), 85.0);
  EXPECT_DOUBLE_EQ(layout.ValueToY(1.0), 32.5);
  EXPECT_DOUBLE_EQ(layout.ValueToY(0.0), 57.5);
}

TEST(ChannelNormalisation, MapsTheRangeToMinusOneToOne) {
  const ChannelNormalisation n = NormalisationOfRange(-5.0, 15.0);
  EXPECT_DOUBLE_EQ(n.offset, 5.0);
  EXPECT_DOUBLE_EQ(n.scale, 0.1);
  EXPECT_DOUBLE_EQ(n.Normalise(15.0), 1.0);
  EXPECT_DOUBLE_EQ(n.Normalise(-5.0), -1.0);
  EXPECT_DOUBLE_EQ(n.Normalise(10.0), 0.5);
  EXPECT_DOUBLE_EQ(n.Denormalise(0.5), 10.0);
  EXPECT_DOUBLE_EQ(n.Denormalise(-1.0), -5.0);
  EXPECT_DOUBLE_EQ(n.DenormaliseDelta(0.1), 1.0);  // a drag of 0.1 shown units is 1 degree
  const CurvePoint shown = n.Normalise(CurvePoint{0.25, 0.0});
  EXPECT_DOUBLE_EQ(shown.time, 0.25);
  EXPECT_DOUBLE_EQ(shown.value, -0.5);
  EXPECT_DOUBLE_EQ(n.Denormalise(shown).value, 0.0);
}

TEST(ChannelNormalisation, AFlatRangeKeepsScaleOneAboutItsValue) {
  const ChannelNormalisation n = NormalisationOfRange(3.0, 3.0);
  EXPECT_EQ(n, (ChannelNormalisation{3.0, 1.0}));
  EXPECT_DOUBLE_EQ(n.Normalise(3.0), 0.0);
  EXPECT_DOUBLE_EQ(n.Normalise(4.5), 1.5);
  const ChannelNormalisation identity;
  EXPECT_DOUBLE_EQ(identity.Normalise(-7.0), -7.0);
}

Key MakeKey(double time, const Vec3& xzx, Interpolation interpolation) {
  Key key;
  key.time = time;
  key.xzx = xzx;
  key.interpolation = interpolation;
  return key;
}

// Bone 2: three keys on θ1 = 0, 10, 0 at 0, 1, 2 s; segment [0, 1] Bézier with free handles
// on θ1 (out of key 0 at (0.25, −5), into key 1 at (0.75, 15)) and auto-clamped ones on the
// flat θ2 = 50 and θ3 = −10 (a third of the segment, flat); [1, 2] linear; key 2 Bézier without
// a next key. Bone 1: one Bézier key. Bone 0: a quaternion track.
Clip MakeClip() {
  Track bezier;
  bezier.bone = 2;
  bezier.keys = {MakeKey(0, Vec3(0, 50, -10), Interpolation::kBezier),
                 MakeKey(1, Vec3(10, 50, -10), Interpolation::kLinear),
                 MakeKey(2, Vec3(0, 50, -10), Interpolation::kBezier)};
  bezier.keys[0].handles[0].out_type = HandleType::kFree;
  bezier.keys[0].handles[0].out = {0.25, -5};
  bezier.keys[1].handles[0].in_type = HandleType::kFree;
  bezier.keys[1].handles[0].in = {-0.25, 5};
  Track single;
  single.bone = 1;
  single.keys = {MakeKey(0.5, Vec3(1, 2, 3), Interpolation::kBezier)};
  Track quaternion;
  quaternion.bone = 0;
  quaternion.quaternion = true;
  quaternion.keys = {MakeKey(0.5, Vec3::Zero(), Interpolation::kLinear)};
  Clip clip;
  clip.tracks = {quaternion, single, bezier};
  return clip;
}

void ExpectItem(const GraphItem& item, GraphPoint ref, CurvePoint position, CurvePoint key) {
  EXPECT_EQ(item.ref, ref);
  EXPECT_DOUBLE_EQ(item.position.time, position.time);
  EXPECT_DOUBLE_EQ(item.position.value, position.value);
  EXPECT_DOUBLE_EQ(item.key_position.time, key.time);
  EXPECT_DOUBLE_EQ(item.key_position.value, key.value);
}

// The linear segment [1, 2] shows the vector handles that keep it straight.
TEST(GraphItems, KeysAndTheHandlesOfShapedSegments) {
  const Clip clip = MakeClip();
  const std::vector<int> bones = {2, 0, 5, 1};  // 0: quaternion, 5: no track
  const std::vector<GraphItem> items = GraphItems(clip, bones, {true, false, true});
  ASSERT_EQ(items.size(), 16u);
  const GraphPart key = GraphPart::kKey, in = GraphPart::kInHandle, out = GraphPart::kOutHandle;
  ExpectItem(items[0], {2, 0.0, 0, key}, {0, 0}, {0, 0});
  ExpectItem(items[1], {2, 0.0, 0, out}, {0.25, -5}, {0, 0});
  ExpectItem(items[2], {2, 1.0, 0, key}, {1, 10}, {1, 10});
  ExpectItem(items[3], {2, 1.0, 0, in}, {0.75, 15}, {1, 10});
  ExpectItem(items[4], {2, 1.0, 0, out}, {4.0 / 3, 10 - 10.0 / 3}, {1, 10});  // a third to key 2
  ExpectItem(items[5], {2, 2.0, 0, key}, {2, 0}, {2, 0});
  ExpectItem(items[6], {2, 2.0, 0, in}, {5.0 / 3, 10.0 / 3}, {2, 0});  // no out: no next key
  ExpectItem(items[7], {2, 0.0, 2, key}, {0, -10}, {0, -10});
  ExpectItem(items[8], {2, 0.0, 2, out}, {1.0 / 3, -10}, {0, -10});
  ExpectItem(items[9], {2, 1.0, 2, key}, {1, -10}, {1, -10});
  ExpectItem(items[10], {2, 1.0, 2, in}, {2.0 / 3, -10}, {1, -10});
  ExpectItem(items[11], {2, 1.0, 2, out}, {4.0 / 3, -10}, {1, -10});
  ExpectItem(items[12], {2, 2.0, 2, key}, {2, -10}, {2, -10});
  ExpectItem(items[13], {2, 2.0, 2, in}, {5.0 / 3, -10}, {2, -10});
  ExpectItem(items[14], {1, 0.5, 0, key}, {0.5, 1}, {0.5, 1});  // a lone key has no handles
  ExpectItem(items[15], {1, 0.5, 2, key}, {0.5, 3}, {0.5, 3});

  EXPECT_TRUE(GraphItems(clip, bones, {false, false, false}).empty());
  EXPECT_EQ(GraphItems(clip, std::vector<int>{1}, {false, true, false}).size(), 1u);
}

// Rotation about z by `degrees` as a quaternion track key's (x, y, z, w): xzx = (0, degrees, 0).
Vec4 AboutZ(double degrees) {
  const double half = degrees * std::numbers::pi / 360;
  return Vec4(0, 0, std::sin(half), std::cos(half));
}

// Bone 0, slerp from 20 to 60 degrees about z between 0.5 s and 1.5 s: θ2 = 40 at 1 s.
Track MakeQuaternionTrack() {
  Track track;
  track.quaternion = true;
  track.keys = {MakeKey(0.5, Vec3::Zero(), Interpolation::kLinear),
                MakeKey(1.5, Vec3::Zero(), Interpolation::kLinear)};
  track.keys[0].rotation = AboutZ(20);
  track.keys[1].rotation = AboutZ(60);
  return track;
}

TEST(CurveNormalisation, CoversKeysAndShownHandles) {
  const Clip clip = MakeClip();
  const Track& bezier = *clip.FindTrack(2);
  const ChannelNormalisation theta1 = CurveNormalisation(bezier, 0);  // handles at −5 and 15
  EXPECT_DOUBLE_EQ(theta1.offset, 5.0);
  EXPECT_DOUBLE_EQ(theta1.scale, 0.1);
  EXPECT_EQ(CurveNormalisation(bezier, 1), (ChannelNormalisation{50.0, 1.0}));  // flat
  EXPECT_EQ(CurveNormalisation(bezier, 2), (ChannelNormalisation{-10.0, 1.0}));
  EXPECT_EQ(CurveNormalisation(*clip.FindTrack(1), 1), (ChannelNormalisation{2.0, 1.0}));
  EXPECT_EQ(CurveNormalisation(Track{}, 0), ChannelNormalisation{});

  // A quaternion track: its angles at the keys, θ2 = 20 and 60.
  const ChannelNormalisation theta2 = CurveNormalisation(MakeQuaternionTrack(), 1);
  EXPECT_NEAR(theta2.offset, 40.0, 1e-9);
  EXPECT_NEAR(theta2.scale, 0.05, 1e-12);
}

TEST(ItemNormalisations, OnePerItemFromItsCurve) {
  const Clip clip = MakeClip();
  std::vector<GraphItem> items = GraphItems(clip, std::vector<int>{2, 1}, {true, false, true});
  items.push_back({{7, 0.0, 0, GraphPart::kKey}, {0, 4}, {0, 4}});  // bone 7 has no track
  const std::vector<ChannelNormalisation> n = ItemNormalisations(clip, items);
  ASSERT_EQ(n.size(), 17u);
  for (int i = 0; i < 7; ++i) {
    EXPECT_DOUBLE_EQ(n[i].offset, 5.0) << i;
    EXPECT_DOUBLE_EQ(n[i].scale, 0.1) << i;
  }
  for (int i = 7; i < 14; ++i) EXPECT_EQ(n[i], (ChannelNormalisation{-10.0, 1.0})) << i;
  EXPECT_EQ(n[14], (ChannelNormalisation{1.0, 1.0}));
  EXPECT_EQ(n[15], (ChannelNormalisation{3.0, 1.0}));
  EXPECT_EQ(n[16], ChannelNormalisation{});

  const std::vector<CurvePoint> shown = ShownPositions(items, n);
  EXPECT_DOUBLE_EQ(shown[1].value, -1.0);  // the out-handle at −5
  EXPECT_DOUBLE_EQ(shown[2].value, 0.5);   // key 1 at 10
  EXPECT_DOUBLE_EQ(shown[3].value, 1.0);   // the in-handle at 15
  EXPECT_DOUBLE_EQ(shown[3].time, 0.75);
  EXPECT_DOUBLE_EQ(shown[7].value, 0.0);
  EXPECT_DOUBLE_EQ(ShownPositions(items, {})[3].value, 15.0);
}

GraphItem ItemAt(double time, double value, GraphPart part = GraphPart::kKey) {
  return {{0, time, 0, part}, {time, value}, {time, value}};
}

TEST(HitTest, PicksTheNearestWithinTheRadius) {
  const GraphLayout layout = MakeLayout();
  const std::vector<GraphItem> items = {ItemAt(1.0, 0), ItemAt(1.2, 0)};  // (60, 45), (70, 45)
  EXPECT_EQ(HitTest(items, layout, {}, {64, 45}, 5.0), 0);
  EXPECT_EQ(HitTest(items, layout, {}, {66, 45}, 5.0), 1);
  EXPECT_EQ(HitTest(items, layout, {}, {63, 49}, 5.0), 0);   // 3-4-5: on the radius
  EXPECT_EQ(HitTest(items, layout, {}, {60, 51}, 5.0), -1);  // 6 px below the first
  EXPECT_EQ(HitTest(items, layout, {}, {60, 51}, 6.0), 0);
  EXPECT_EQ(HitTest({}, layout, {}, {60, 45}, 5.0), -1);
}

TEST(HitTest, PrefersAHandleOverAKeyAtEqualDistance) {
  const GraphLayout layout = MakeLayout();
  const GraphItem key = ItemAt(1.0, 0);                             // (60, 45)
  const GraphItem handle = ItemAt(1.25, 0, GraphPart::kOutHandle);  // (72.5, 45)
  const ScreenPoint middle{66.25, 45};                              // 6.25 px from both
  EXPECT_EQ(HitTest(std::vector<GraphItem>{key, handle}, layout, {}, middle, 7.0), 1);
  EXPECT_EQ(HitTest(std::vector<GraphItem>{handle, key}, layout, {}, middle, 7.0), 0);
  const GraphItem other_key = ItemAt(1.25, 0);
  EXPECT_EQ(HitTest(std::vector<GraphItem>{key, other_key}, layout, {}, middle, 7.0), 0);
  // Nearer still wins over a handle.
  EXPECT_EQ(HitTest(std::vector<GraphItem>{key, handle}, layout, {}, {66, 45}, 7.0), 0);
}

TEST(HitTest, UsesTheShownPositions) {
  const GraphLayout layout = MakeLayout();
  const std::vector<GraphItem> items = {ItemAt(1.0, 15)};
  const std::vector<ChannelNormalisation> n = {{5.0, 0.1}};  // 15 degrees shown as 1: y = 42.5
  EXPECT_EQ(HitTest(items, layout, n, {60, 42.5}, 1.0), 0);
  EXPECT_EQ(HitTest(items, layout, {}, {60, 42.5}, 1.0), -1);  // at y = 7.5 unnormalised
  EXPECT_EQ(HitTest(items, layout, {}, {60, 7.5}, 1.0), 0);
}

TEST(ItemsInRect, CornersInAnyOrderEdgesIncluded) {
  const GraphLayout layout = MakeLayout();
  const std::vector<GraphItem> items = {
      ItemAt(0.5, 0),                         // (35, 45)
      ItemAt(1.0, 4),                         // (60, 35)
      ItemAt(1.5, -4),                        // (85, 55)
      ItemAt(1.0, 10, GraphPart::kInHandle),  // (60, 20)
  };
  EXPECT_EQ(ItemsInRect(items, layout, {}, {{85, 35}, {35, 56}}), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(ItemsInRect(items, layout, {}, {{35, 56}, {85, 35}}), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(ItemsInRect(items, layout, {}, {{60, 35}, {60, 20}}), (std::vector<int>{1, 3}));
  EXPECT_TRUE(ItemsInRect(items, layout, {}, {{36, 36}, {84, 54}}).empty());
  // Normalised by {0, 0.5}, the second item is shown at 2 (y = 40) and leaves the box.
  const std::vector<ChannelNormalisation> n(4, ChannelNormalisation{0.0, 0.5});
  EXPECT_EQ(ItemsInRect(items, layout, n, {{60, 35}, {60, 20}}), (std::vector<int>{3}));
}

// θ1: 0 at 0.5 s, 8 at 1.3 s, with `first` interpolation between them. On MakeLayout the grid
// of 51 samples every 0.04 s (2 px) misses both key times.
Track TwoKeys(Interpolation first) {
  Track track;
  track.keys = {MakeKey(0.5, Vec3::Zero(), first), MakeKey(1.3, Vec3(8, 0, 0), first)};
  return track;
}

TEST(CurvePolyline, IncludesTheKeysAndIsFlatOutsideThem) {
  const GraphLayout layout = MakeLayout();
  const std::vector<ScreenPoint> line = CurvePolyline(TwoKeys(Interpolation::kLinear), 0, layout);
  ASSERT_EQ(line.size(), 53u);
  EXPECT_DOUBLE_EQ(line.front().x, 10.0);
  EXPECT_DOUBLE_EQ(line.back().x, 110.0);
  for (size_t i = 1; i < line.size(); ++i) {
    EXPECT_GT(line[i].x, line[i - 1].x);
    EXPECT_LE(line[i].x - line[i - 1].x, 2.0 + 1e-9);
  }
  EXPECT_DOUBLE_EQ(line[13].x, 35.0);  // key 0 after the 13 samples up to 0.48 s
  EXPECT_DOUBLE_EQ(line[13].y, 45.0);
  EXPECT_DOUBLE_EQ(line[34].x, 75.0);  // key 1 after the samples up to 1.28 s
  EXPECT_DOUBLE_EQ(line[34].y, 25.0);
  EXPECT_DOUBLE_EQ(line[26].x, 60.0);  // 1 s: 5 degrees
  EXPECT_DOUBLE_EQ(line[26].y, 32.5);
  for (const ScreenPoint& p : line) {
    if (p.x <= 35.0) {
      EXPECT_DOUBLE_EQ(p.y, 45.0) << p.x;
    }
    if (p.x >= 75.0) {
      EXPECT_DOUBLE_EQ(p.y, 25.0) << p.x;
    }
  }
}

TEST(CurvePolyline, KeysOutsideTheViewAreNotAdded) {
  Track track;
  track.keys = {MakeKey(-1.0, Vec3::Zero(), Interpolation::kLinear),
                MakeKey(4.0, Vec3(10, 0, 0), Interpolation::kLinear)};
  const std::vector<ScreenPoint> line = CurvePolyline(track, 0, MakeLayout());
  ASSERT_EQ(line.size(), 51u);
  EXPECT_DOUBLE_EQ(line[25].x, 60.0);
  EXPECT_DOUBLE_EQ(line[25].y, 35.0);      // 1 s: 4 degrees
  EXPECT_DOUBLE_EQ(line.front().y, 40.0);  // 0 s: 2 degrees
}

TEST(CurvePolyline, AStepJumpsAtTheKeyTime) {
  const std::vector<ScreenPoint> line =
      CurvePolyline(TwoKeys(Interpolation::kStep), 0, MakeLayout());
  ASSERT_EQ(line.size(), 54u);
  EXPECT_DOUBLE_EQ(line[33].y, 45.0);  // 1.28 s: the step still holds 0
  EXPECT_DOUBLE_EQ(line[34].x, 75.0);  // the step's value at key 1's time
  EXPECT_DOUBLE_EQ(line[34].y, 45.0);
  EXPECT_DOUBLE_EQ(line[35].x, 75.0);  // then key 1
  EXPECT_DOUBLE_EQ(line[35].y, 25.0);
}

TEST(CurvePolyline, ShowsValuesThroughTheNormalisation) {
  const ChannelNormalisation n{5.0, 0.25};  // 0 shown as −1.25, 8 as 0.75
  const std::vector<ScreenPoint> line =
      CurvePolyline(TwoKeys(Interpolation::kLinear), 0, MakeLayout(), n);
  EXPECT_DOUBLE_EQ(line.front().y, 48.125);
  EXPECT_DOUBLE_EQ(line[13].y, 48.125);
  EXPECT_DOUBLE_EQ(line.back().y, 43.125);
}

TEST(CurvePolyline, AQuaternionTrackAsAngles) {
  const Track track = MakeQuaternionTrack();
  const std::vector<ScreenPoint> theta2 = CurvePolyline(track, 1, MakeLayout());
  ASSERT_EQ(theta2.size(), 53u);              // both key times (0.5 s, 1.5 s) are off the grid
  EXPECT_NEAR(theta2.front().y, -5.0, 1e-9);  // 20 degrees before the first key
  EXPECT_DOUBLE_EQ(theta2[13].x, 35.0);
  EXPECT_NEAR(theta2[13].y, -5.0, 1e-9);
  EXPECT_DOUBLE_EQ(theta2[26].x, 60.0);
  EXPECT_NEAR(theta2[26].y, -55.0, 1e-9);      // halfway: 40 degrees
  EXPECT_NEAR(theta2.back().y, -105.0, 1e-9);  // 60 degrees after the last key
  for (const ScreenPoint& p : CurvePolyline(track, 0, MakeLayout())) {
    EXPECT_NEAR(p.y, 45.0, 1e-9);  // θ1 stays 0
  }
}

// Twist about x from 170° to 190° the short way: the principal angles would jump from 180 to
// −180 halfway; the curve stays continuous instead.
TEST(CurvePolyline, AQuaternionTrackStaysContinuousAcross180) {
  Track track;
  track.quaternion = true;
  track.keys = {MakeKey(0, Vec3::Zero(), Interpolation::kLinear),
                MakeKey(1, Vec3::Zero(), Interpolation::kLinear)};
  const double a = 170 * std::numbers::pi / 360, b = 190 * std::numbers::pi / 360;
  track.keys[0].rotation = Vec4(std::sin(a), 0, 0, std::cos(a));
  track.keys[1].rotation = Vec4(std::sin(b), 0, 0, std::cos(b));
  const GraphLayout layout(0, 0, 100, 100, 0, 1, 160, 200);  // 0.4 degrees per pixel
  const std::vector<ScreenPoint> line = CurvePolyline(track, 0, layout);
  ASSERT_GT(line.size(), 10u);
  for (size_t i = 1; i < line.size(); ++i) {
    EXPECT_LT(std::abs(line[i].y - line[i - 1].y), 5.0) << i;  // 2 px of time: 0.4° of twist
  }
  EXPECT_NEAR(layout.YToValue(line.back().y), 190, 1e-6);
}

}  // namespace
}  // namespace marionette::view
