// Handle edits and interpolation conversions: what they promise about the curve.
#include "core/animation/handle_edits.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/animation/sample_track.h"

namespace marionette::animation {
namespace {

Track RandomTrack(unsigned seed, Interpolation interpolation, int count = 6) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> angle(-120, 120), gap(0.1, 1.5);
  Track track{0, {}};
  double t = 0.25;
  for (int k = 0; k < count; ++k, t += gap(random)) {
    track.keys.push_back(Key{t, {angle(random), angle(random), angle(random)}, interpolation});
  }
  return track;
}

// Samples two tracks at 50 times per segment and returns the largest difference (degrees).
double LargestDifference(const Track& a, const Track& b) {
  double worst = 0;
  for (size_t k = 0; k + 1 < a.keys.size(); ++k) {
    for (int i = 0; i <= 50; ++i) {
      const double t = a.keys[k].time + (a.keys[k + 1].time - a.keys[k].time) * i / 50;
      worst = std::max(worst, (SampleTrack(a, t) - SampleTrack(b, t)).cwiseAbs().maxCoeff());
    }
  }
  return worst;
}

// The cross product of a key's two handle offsets: zero when they are collinear.
double Cross(const Track& track, size_t k, int channel) {
  const HandleOffset in = EffectiveHandle(track.keys, k, channel, HandleSide::kIn);
  const HandleOffset out = EffectiveHandle(track.keys, k, channel, HandleSide::kOut);
  return in.dt * out.dv - in.dv * out.dt;
}

TEST(HandleEdits, CatmullRomToBezierKeepsTheCurve) {
  const Track catmull_rom = RandomTrack(1, Interpolation::kCatmullRom);
  Track converted = catmull_rom;
  for (size_t k = 0; k < converted.keys.size(); k += 2) {  // every other segment
    ConvertInterpolation(converted.keys, k, Interpolation::kBezier);
  }
  EXPECT_EQ(converted.keys[0].interpolation, Interpolation::kBezier);
  EXPECT_EQ(converted.keys[1].interpolation, Interpolation::kCatmullRom);
  EXPECT_LT(LargestDifference(catmull_rom, converted), 1e-10);
  // ... and back again.
  for (size_t k = 0; k < converted.keys.size(); ++k) {
    ConvertInterpolation(converted.keys, k, Interpolation::kCatmullRom);
  }
  EXPECT_LT(LargestDifference(catmull_rom, converted), 1e-10);
}

TEST(HandleEdits, LinearToBezierKeepsTheStraightLines) {
  const Track linear = RandomTrack(2, Interpolation::kLinear);
  Track converted = linear;
  for (size_t k = 0; k < converted.keys.size(); ++k) {
    ConvertInterpolation(converted.keys, k, Interpolation::kBezier);
  }
  EXPECT_EQ(converted.keys[2].handles[1].in_type, HandleType::kVector);
  EXPECT_LT(LargestDifference(linear, converted), 1e-10);
  for (size_t k = 0; k < converted.keys.size(); ++k) {
    ConvertInterpolation(converted.keys, k, Interpolation::kLinear);
  }
  EXPECT_LT(LargestDifference(linear, converted), 1e-10);
}

// Converting one segment leaves a Bézier neighbour whose key has aligned handles unchanged.
TEST(HandleEdits, ConvertingASegmentKeepsItsNeighbours) {
  Track track = RandomTrack(3, Interpolation::kBezier, 4);
  track.keys[1].interpolation = Interpolation::kCatmullRom;
  MoveHandle(track.keys, 1, 0, HandleSide::kIn, {-0.2, 15});  // key 1: both sides aligned
  ASSERT_EQ(track.keys[1].handles[0].out_type, HandleType::kAligned);
  const Track before = track;
  ConvertInterpolation(track.keys, 1, Interpolation::kBezier);
  double worst = 0;
  for (int i = 0; i <= 50; ++i) {  // segment 0 (ends at key 1) is unchanged
    const double t = before.keys[0].time + (before.keys[1].time - before.keys[0].time) * i / 50;
    worst = std::max(worst, (SampleTrack(before, t) - SampleTrack(track, t)).norm());
  }
  EXPECT_LT(worst, 1e-10);
  EXPECT_LT(LargestDifference(before, track), 1e-10);  // and segment 1 kept its Catmull-Rom curve
}

TEST(HandleEdits, DraggingAnAutoHandleAlignsBothSides) {
  Track track = RandomTrack(4, Interpolation::kBezier, 3);
  MoveHandle(track.keys, 1, 2, HandleSide::kOut, {0.3, 12});
  const ChannelHandles& handles = track.keys[1].handles[2];
  EXPECT_EQ(handles.in_type, HandleType::kAligned);
  EXPECT_EQ(handles.out_type, HandleType::kAligned);
  EXPECT_EQ(handles.out, (HandleOffset{0.3, 12}));
  EXPECT_NEAR(Cross(track, 1, 2), 0, 1e-12);
  EXPECT_LT(EffectiveHandle(track.keys, 1, 2, HandleSide::kIn).dv, 0);  // opposite the out-side
}

// An aligned handle stays collinear after its twin is moved, and keeps its time extent.
TEST(HandleEdits, AnAlignedHandleStaysCollinearWhenItsTwinMoves) {
  Track track = RandomTrack(5, Interpolation::kBezier, 3);
  SetHandleType(track.keys, 1, 0, HandleSide::kIn, HandleType::kAligned);
  SetHandleType(track.keys, 1, 0, HandleSide::kOut, HandleType::kAligned);
  const double in_extent = track.keys[1].handles[0].in.dt;
  for (const HandleOffset out :
       {HandleOffset{0.1, 40}, HandleOffset{0.6, -3}, HandleOffset{0, 5}}) {
    MoveHandle(track.keys, 1, 0, HandleSide::kOut, out);
    EXPECT_NEAR(Cross(track, 1, 0), 0, 1e-9);
    const HandleOffset in = EffectiveHandle(track.keys, 1, 0, HandleSide::kIn);
    if (out.dt != 0) {
      EXPECT_DOUBLE_EQ(in.dt, in_extent);
    }
    EXPECT_LE(in.dv * out.dv, 0);  // on the other side
  }
}

TEST(HandleEdits, MovingAVectorSideMakesItFreeAndKeepsTheOther) {
  Track track = RandomTrack(6, Interpolation::kBezier, 3);
  SetHandleType(track.keys, 1, 1, HandleSide::kIn, HandleType::kVector);
  SetHandleType(track.keys, 1, 1, HandleSide::kOut, HandleType::kVector);
  const HandleOffset in = EffectiveHandle(track.keys, 1, 1, HandleSide::kIn);
  MoveHandle(track.keys, 1, 1, HandleSide::kOut, {-0.5, 2});  // dt clamped onto its side
  EXPECT_EQ(track.keys[1].handles[1].out_type, HandleType::kFree);
  EXPECT_EQ(track.keys[1].handles[1].out, (HandleOffset{0, 2}));
  EXPECT_EQ(track.keys[1].handles[1].in_type, HandleType::kVector);
  EXPECT_EQ(EffectiveHandle(track.keys, 1, 1, HandleSide::kIn), in);
}

// Making a side free or aligned does not move the curve; making it computed zeroes its offset.
TEST(HandleEdits, SettingAStoredTypeKeepsTheCurve) {
  const Track before = RandomTrack(7, Interpolation::kBezier);
  Track track = before;
  for (size_t k = 0; k < track.keys.size(); ++k) {
    for (int c = 0; c < 3; ++c) {
      SetHandleType(track.keys, k, c, HandleSide::kOut, HandleType::kFree);
      SetHandleType(track.keys, k, c, HandleSide::kIn, HandleType::kFree);
    }
  }
  EXPECT_LT(LargestDifference(before, track), 1e-10);
  SetHandleType(track.keys, 2, 1, HandleSide::kIn, HandleType::kAutoClamped);
  EXPECT_EQ(track.keys[2].handles[1].in, HandleOffset{});
}

}  // namespace
}  // namespace marionette::animation
