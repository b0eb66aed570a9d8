#include "core/animation/catmull_rom.h"

#include <gtest/gtest.h>

#include "core/animation/sample_track.h"

namespace marionette::animation {
namespace {

// Keys at non-uniform times 0, 1, 3 with first-channel values 0, 10, 40.
Track NonUniformTrack() {
  Track track;
  track.bone = 0;
  track.keys = {{0.0, Vec3(0, 1, 2)}, {1.0, Vec3(10, 1, -3)}, {3.0, Vec3(40, 5, 7)}};
  return track;
}

TEST(CatmullRom, TangentsAreCentralInsideAndOneSidedAtTheEnds) {
  const Track track = NonUniformTrack();
  EXPECT_DOUBLE_EQ(CatmullRomTangent(track.keys, 0).x(), 10.0);        // (10 − 0) / 1
  EXPECT_DOUBLE_EQ(CatmullRomTangent(track.keys, 1).x(), 40.0 / 3.0);  // (40 − 0) / 3
  EXPECT_DOUBLE_EQ(CatmullRomTangent(track.keys, 2).x(), 15.0);        // (40 − 10) / 2
}

TEST(CatmullRom, HandComputedValuesOnANonUniformInterval) {
  // t = 2 in [1, 3]: s = ½, Δ = 2, h = (½, ⅛, ½, −⅛):
  // c = ½·10 + ⅛·2·(40/3) + ½·40 − ⅛·2·15 = 295/12.
  const Track track = NonUniformTrack();
  EXPECT_NEAR(SampleTrack(track, 2.0).x(), 295.0 / 12.0, 1e-13);
  // t = ½ in [0, 1]: c = ⅛·10 + ½·10 − ⅛·(40/3) = 55/12.
  EXPECT_NEAR(SampleTrack(track, 0.5).x(), 55.0 / 12.0, 1e-13);
}

TEST(CatmullRom, PassesThroughEveryKey) {
  const Track track = NonUniformTrack();
  for (const Key& key : track.keys) {
    EXPECT_NEAR((SampleTrack(track, key.time) - key.xzx).norm(), 0.0, 1e-13) << key.time;
  }
}

TEST(CatmullRom, FirstDerivativeIsContinuousAtInteriorKeys) {
  Track track;
  track.keys = {{0.0, Vec3(0, 0, 0)},
                {0.4, Vec3(30, -10, 5)},
                {1.5, Vec3(-20, 40, 5)},
                {1.7, Vec3(10, 0, -60)},
                {4.0, Vec3(0, 0, 0)}};
  const double h = 1e-6;
  for (size_t k = 1; k + 1 < track.keys.size(); ++k) {
    const double t = track.keys[k].time;
    const Vec3 left = (SampleTrack(track, t) - SampleTrack(track, t - h)) / h;
    const Vec3 right = (SampleTrack(track, t + h) - SampleTrack(track, t)) / h;
    EXPECT_NEAR((left - right).norm(), 0.0, 1e-3 * (1 + left.norm())) << "key " << k;
    EXPECT_NEAR((right - CatmullRomTangent(track.keys, k)).norm(), 0.0, 1e-3 * (1 + right.norm()));
  }
}

TEST(CatmullRom, HermiteBasisEndpoints) {
  const Vec3 p0(1, 2, 3), p1(4, 5, 6), m0(7, 8, 9), m1(-1, -2, -3);
  EXPECT_EQ(HermiteValue(0, 2, p0, m0, p1, m1), p0);
  EXPECT_EQ(HermiteValue(1, 2, p0, m0, p1, m1), p1);
}

}  // namespace
}  // namespace marionette::animation
