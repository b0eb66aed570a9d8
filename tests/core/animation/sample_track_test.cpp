#include "core/animation/sample_track.h"

#include <gtest/gtest.h>

#include <random>

#include "core/io/seed_rig_reader.h"
#include "tests/support/test_data.h"

namespace marionette::animation {
namespace {

Track ThreeKeys(Interpolation interpolation) {
  Track track;
  track.keys = {{1.0, Vec3(0, 0, 0), interpolation},
                {2.0, Vec3(10, -20, 90), interpolation},
                {4.0, Vec3(30, 0, 0), interpolation}};
  return track;
}

TEST(SampleTrack, NoKeyIsRestAndOneKeyIsConstant) {
  Track empty;
  EXPECT_EQ(SampleTrack(empty, 3.0), Vec3::Zero());
  Track one;
  one.keys = {{2.0, Vec3(1, 2, 3)}};
  EXPECT_EQ(SampleTrack(one, -5.0), Vec3(1, 2, 3));
  EXPECT_EQ(SampleTrack(one, 2.0), Vec3(1, 2, 3));
  EXPECT_EQ(SampleTrack(one, 50.0), Vec3(1, 2, 3));
}

TEST(SampleRootTranslation, LinearBetweenKeysAndClampedOutside) {
  Clip clip;
  EXPECT_EQ(SampleRootTranslation(clip, 1.0), Vec3::Zero());
  clip.root_translation = {{0.5, Vec3(1, 2, 3)}, {1.0, Vec3(3, 2, 1)}, {2.0, Vec3(3, 6, 1)}};
  EXPECT_EQ(SampleRootTranslation(clip, 0.0), Vec3(1, 2, 3));
  EXPECT_EQ(SampleRootTranslation(clip, 0.75), Vec3(2, 2, 2));
  EXPECT_EQ(SampleRootTranslation(clip, 1.0), Vec3(3, 2, 1));
  EXPECT_EQ(SampleRootTranslation(clip, 1.25), Vec3(3, 3, 1));
  EXPECT_EQ(SampleRootTranslation(clip, 9.0), Vec3(3, 6, 1));
  EXPECT_EQ(clip.StartTime(), 0.5);  // no tracks: the translation keys give the span
  EXPECT_EQ(clip.EndTime(), 2.0);
}

TEST(SampleTrack, ClampsOutsideTheKeys) {
  for (Interpolation i :
       {Interpolation::kCatmullRom, Interpolation::kLinear, Interpolation::kStep}) {
    const Track track = ThreeKeys(i);
    EXPECT_EQ(SampleTrack(track, 0.0), Vec3(0, 0, 0));
    EXPECT_EQ(SampleTrack(track, -1e9), Vec3(0, 0, 0));
    EXPECT_EQ(SampleTrack(track, 4.5), Vec3(30, 0, 0));
    EXPECT_EQ(SampleTrack(track, 1e9), Vec3(30, 0, 0));
  }
}

TEST(SampleTrack, LinearAndStepSegments) {
  EXPECT_TRUE(SampleTrack(ThreeKeys(Interpolation::kLinear), 3.0).isApprox(Vec3(20, -10, 45)));
  EXPECT_EQ(SampleTrack(ThreeKeys(Interpolation::kStep), 3.9), Vec3(10, -20, 90));
  EXPECT_EQ(SampleTrack(ThreeKeys(Interpolation::kStep), 4.0), Vec3(30, 0, 0));
}

TEST(SampleTrack, TheLeftKeyChoosesTheSegmentInterpolation) {
  Track track = ThreeKeys(Interpolation::kCatmullRom);
  track.keys[1].interpolation = Interpolation::kStep;
  EXPECT_EQ(SampleTrack(track, 3.0), Vec3(10, -20, 90));  // step segment [2, 4]
  EXPECT_NE(SampleTrack(track, 1.5), Vec3(5, -10, 45));   // Catmull-Rom segment [1, 2]
}

TEST(SampleTrack, HintedSamplingEqualsPlainSampling) {
  Track track;
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> value(-90, 90), gap(0.05, 0.5);
  double t = 0;
  for (int k = 0; k < 30; ++k) {
    track.keys.push_back({t, Vec3(value(rng), value(rng), value(rng))});
    t += gap(rng);
  }
  size_t hint = 0;
  for (double time = -0.5; time < t + 0.5; time += 1.0 / 60) {
    EXPECT_EQ(SampleTrack(track, time, &hint), SampleTrack(track, time));
  }
  std::uniform_real_distribution<double> seek(-1, t + 1);
  for (int i = 0; i < 500; ++i) {
    const double time = seek(rng);
    EXPECT_EQ(SampleTrack(track, time, &hint), SampleTrack(track, time));
  }
}

TEST(SampleClip, BonesWithoutTracksAreAtRest) {
  Clip clip;
  Track track = ThreeKeys(Interpolation::kLinear);
  track.bone = 2;
  clip.tracks.push_back(track);
  std::vector<Vec3> xzx;
  SampleClip(clip, 3.0, 4, &xzx);
  ASSERT_EQ(xzx.size(), 4u);
  EXPECT_EQ(xzx[0], Vec3::Zero());
  EXPECT_TRUE(xzx[2].isApprox(Vec3(20, -10, 45)));
  EXPECT_EQ(clip.StartTime(), 1.0);
  EXPECT_EQ(clip.EndTime(), 4.0);
  EXPECT_EQ(clip.KeyCount(), 3);
}

TEST(SampleTrack, RobotArmSpinIsNotWrapped) {
  // Bone 6 keys (θ3): 0 at 0 s, −360 at 0.5 s, 0 at 1 s. At 0.25 s with m0 = −720/s and
  // m1 = (0 − 0)/1 = 0: c = ⅛·½·(−720) + ½·(−360) = −225; at 0.5 s exactly −360. At 0.75 s the
  // key at 1 s has m2 = (0 − (−360))/(5 − 0.5) = 80: c = ½·(−360) − ⅛·½·80 = −185.
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/robot-arm.json");
  Result<io::RigFile> seed = io::ReadSeedRig(testing::SharedDataPath("seed-rigs/robot-arm.json"));
  ASSERT_TRUE(seed.ok()) << seed.error().message;
  const Track* spin = seed->clip.FindTrack(6);
  ASSERT_NE(spin, nullptr);
  EXPECT_NEAR(SampleTrack(*spin, 0.5).z(), -360.0, 1e-12);
  EXPECT_NEAR(SampleTrack(*spin, 0.25).z(), -225.0, 1e-12);
  EXPECT_NEAR(SampleTrack(*spin, 0.75).z(), -185.0, 1e-12);
  EXPECT_NEAR(SampleTrack(*spin, 5.5).z(), -360.0, 1e-12);
}

}  // namespace
}  // namespace marionette::animation
