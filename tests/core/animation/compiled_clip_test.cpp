#include "core/animation/compiled_clip.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/animation/sample_track.h"

namespace marionette::animation {
namespace {

// Four bones: bone 0 Catmull-Rom through three keys, bone 2 linear, no track for bones 1 and 3,
// a track of bone 7 (not in the skeleton), and a root translation.
Clip FourBoneClip() {
  Clip clip;
  clip.tracks.push_back({.bone = 0,
                         .keys = {{.time = 0, .xzx = Vec3(0, 10, 0)},
                                  {.time = 1, .xzx = Vec3(30, 80, -20)},
                                  {.time = 2.5, .xzx = Vec3(-40, 5, 170)}}});
  clip.tracks.push_back(
      {.bone = 2,
       .keys = {{.time = 0.5, .xzx = Vec3(0, 0, 0), .interpolation = Interpolation::kLinear},
                {.time = 2, .xzx = Vec3(90, -45, 12), .interpolation = Interpolation::kLinear}}});
  clip.tracks.push_back(
      {.bone = 7, .keys = {{.time = 0, .xzx = Vec3(1, 2, 3)}, {.time = 1, .xzx = Vec3(4, 5, 6)}}});
  clip.root_translation = {{0.25, Vec3(0, 0, 0)}, {1.75, Vec3(1, -2, 0.5)}};
  return clip;
}

// Every bone sampled in playback order (one cursor per bone) matches SampleClip within the
// contract, 1e-6 × (1° + 170°); bones without a track are exactly zero; the root translation is
// SampleRootTranslation's to the bit.
TEST(CompiledClip, SamplesEveryBoneAsSampleClipDoes) {
  const Clip clip = FourBoneClip();
  const CompiledClip compiled(clip, 4);
  ASSERT_EQ(compiled.bone_count(), 4);
  ClipCursors cursors(4, 0);
  double worst = 0;
  for (int i = -10; i <= 310; ++i) {
    const double t = i / 100.0;
    std::vector<Vec3> reference;
    SampleClip(clip, t, 4, &reference);
    for (int b = 0; b < 4; ++b) {
      EXPECT_FALSE(compiled.quaternion(b));
      const Float4 s = compiled.Sample(b, t, &cursors[static_cast<size_t>(b)]);
      for (int c = 0; c < 3; ++c) {
        worst = std::max(worst, std::abs(s[c] - reference[static_cast<size_t>(b)][c]));
      }
      if (b == 1 || b == 3) {
        for (int c = 0; c < 4; ++c) EXPECT_EQ(s[c], 0.0f) << b;
      }
    }
    EXPECT_EQ(compiled.RootTranslation(t), SampleRootTranslation(clip, t)) << t;
  }
  EXPECT_LE(worst, 1e-6 * (1 + 170));
  EXPECT_GT(worst, 0);  // sampled in float, not by the reference
}

// A quaternion track stays one: its bone samples the unit rotation, as SampleTrackRotation does.
TEST(CompiledClip, AQuaternionTrackSamplesItsRotation) {
  Clip clip;
  const Quat q(Eigen::AngleAxisd(2.0, Vec3(1, 2, 3).normalized()));
  clip.tracks.push_back({.bone = 1,
                         .keys = {{.time = 0, .rotation = Vec4(0, 0, 0, 1)},
                                  {.time = 1, .rotation = Vec4(q.x(), q.y(), q.z(), q.w())}},
                         .quaternion = true});
  const CompiledClip compiled(clip, 2);
  EXPECT_FALSE(compiled.quaternion(0));
  ASSERT_TRUE(compiled.quaternion(1));
  uint32_t cursor = 0;
  const Float4 s = compiled.Sample(1, 0.4, &cursor);
  const Quat r = SampleTrackRotation(clip.tracks[0], 0.4);
  EXPECT_NEAR(s[0], r.x(), 1e-6);
  EXPECT_NEAR(s[1], r.y(), 1e-6);
  EXPECT_NEAR(s[2], r.z(), 1e-6);
  EXPECT_NEAR(s[3], r.w(), 1e-6);
}

// An empty clip: every bone at zero angles, no root translation.
TEST(CompiledClip, AnEmptyClipIsTheRestPose) {
  const CompiledClip compiled(Clip{}, 3);
  uint32_t cursor = 0;
  for (int b = 0; b < 3; ++b) {
    const Float4 s = compiled.Sample(b, 0.5, &cursor);
    for (int c = 0; c < 4; ++c) EXPECT_EQ(s[c], 0.0f);
  }
  EXPECT_EQ(compiled.RootTranslation(0.5), Vec3::Zero());
}

}  // namespace
}  // namespace marionette::animation
