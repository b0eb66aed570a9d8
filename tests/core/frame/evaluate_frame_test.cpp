// EvaluateFrame on a two-bone chain along +x (tests/support MakeChain, bones of length 1): the
// values are worked out by hand.
#include "core/frame/evaluate_frame.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "core/edit/open_rig_file.h"
#include "core/frame/float_rig.h"
#include "tests/support/dense_rig.h"
#include "tests/support/float_contract.h"
#include "tests/support/rig_builders.h"
#include "tests/support/test_data.h"

namespace marionette::frame {
namespace {

// The chain with one vertex at its end, weighted fully to bone 1.
rig::Rig ChainWithTipVertex() {
  rig::Rig rig = testing::MakeChainRig(2, 1.0);
  rig.mesh.vertices = MatX3d(1, 3);
  rig.mesh.vertices << 2, 0, 0;
  rig.weights = rig::SkinWeights::FromSparse(1, 1, {1}, {1.0});
  return rig;
}

// Bone 0 bends (θ2, about z) linearly from 0° at t = 0 to 90° at t = 1; the root moves +z.
animation::Clip BendClip() {
  animation::Clip clip;
  animation::Track track;
  track.bone = 0;
  track.keys = {
      {.time = 0, .xzx = Vec3(0, 0, 0), .interpolation = animation::Interpolation::kLinear},
      {.time = 1, .xzx = Vec3(0, 90, 0), .interpolation = animation::Interpolation::kLinear}};
  clip.tracks.push_back(track);
  clip.root_translation = {{0.0, Vec3::Zero()}, {1.0, Vec3(0, 0, 2)}};
  return clip;
}

void ExpectNear(const Vec3& actual, const Vec3& expected) {
  EXPECT_NEAR((actual - expected).norm(), 0.0, 1e-12) << actual.transpose();
}

// `rig` with every other bone's scale axes turned (so that scales act along tilted axes).
rig::Rig WithScaleAxes(rig::Rig rig) {
  std::vector<rig::Bone> bones(rig.skeleton.bones().begin(), rig.skeleton.bones().end());
  for (size_t i = 0; i < bones.size(); i += 2) {
    bones[i].scale_axes = Quat(Eigen::AngleAxisd(0.3 + 0.1 * i, Vec3(1, 2, 3).normalized()));
  }
  rig.skeleton = rig::Skeleton::Create(std::move(bones), "scaled").value();
  return rig;
}

// A translation track on every third bone (linear, then cubic) and a scale track on every
// fourth (step, then Catmull-Rom), of the rig's size.
void AddTranslationsAndScales(const rig::Rig& rig, animation::Clip* clip) {
  using animation::Interpolation;
  const double size = rig.skeleton.RestSize();
  for (int b = 0; b < rig.skeleton.size(); b += 3) {
    clip->translations.push_back(
        {b,
         {{0.0, Vec3::Zero(), Interpolation::kLinear},
          {0.4, size * Vec3(0.05, -0.02, 0.01 * b), Interpolation::kCubicSpline, Vec3(0.1, 0, 0),
           size * Vec3(0, 0.2, -0.1)},
          {1.0, size * Vec3(-0.03, 0.04, 0), Interpolation::kLinear, Vec3(0, 0, 0.3)}}});
  }
  for (int b = 1; b < rig.skeleton.size(); b += 4) {
    clip->scales.push_back({b,
                            {{0.0, Vec3(1, 1, 1), Interpolation::kStep},
                             {0.3, Vec3(1.2, 0.9, 1.1), Interpolation::kCatmullRom},
                             {0.7, Vec3(0.8, 1.3, 1.0)},
                             {1.0, Vec3(1, 1, 1)}}});
  }
}

TEST(EvaluateFrame, HalfwayThroughTheBendTheChainPointsAt45Degrees) {
  const rig::Rig rig = ChainWithTipVertex();
  const Frame frame = EvaluateFrame(rig, BendClip(), 0.5, {.skin = true});
  ASSERT_EQ(frame.xzx.size(), 2u);
  ExpectNear(frame.xzx[0], Vec3(0, 45, 0));
  ExpectNear(frame.root_translation, Vec3(0, 0, 1));
  const double c = std::sqrt(0.5);
  ASSERT_EQ(frame.tips.size(), 2u);
  ExpectNear(frame.tips[0], Vec3(c, c, 1));
  ExpectNear(frame.tips[1], Vec3(2 * c, 2 * c, 1));
  ExpectNear(frame.transforms[1] * Vec3(1, 0, 0), Vec3(c, c, 1));  // bone 1's tail
  ASSERT_EQ(frame.positions.size(), 1u);
  ExpectNear(frame.positions[0].row(0).transpose(), Vec3(2 * c, 2 * c, 1));
  EXPECT_EQ(frame.dqs_fallbacks, 0);
}

TEST(EvaluateFrame, WithoutSkinningThereAreNoPositions) {
  const Frame frame = EvaluateFrame(ChainWithTipVertex(), BendClip(), 1.0);
  EXPECT_TRUE(frame.positions.empty());
  ExpectNear(frame.tips[1], Vec3(0, 2, 2));
}

TEST(EvaluateFrame, AGivenPoseIsUsedInsteadOfAClip) {
  const std::vector<Vec3> pose = {Vec3(0, 0, 0), Vec3(0, -90, 0)};
  PoseOffsets offsets;
  offsets.root_translation = Vec3(1, 0, 0);
  const Frame frame = EvaluatePose(ChainWithTipVertex(), pose, offsets, {.skin = true});
  ExpectNear(frame.tips[0], Vec3(2, 0, 0));
  ExpectNear(frame.tips[1], Vec3(2, -1, 0));
  ExpectNear(frame.positions[0].row(0).transpose(), Vec3(2, -1, 0));
}

// The rest pose gives the rest mesh.
TEST(EvaluateFrame, TheRestPoseGivesTheRestMesh) {
  const rig::Rig rig = ChainWithTipVertex();
  const Frame frame =
      EvaluateFrame(rig, animation::Clip(), 3.0,
                    {.skin = true, .method = skinning::SkinningMethod::kDualQuaternion});
  EXPECT_EQ(frame.positions[0], rig.mesh.vertices);
}

TEST(EvaluateFrameJob, InvalidInputsAreRefusedAndLeaveTheOutputAlone) {
  const rig::Rig rig = ChainWithTipVertex();
  const animation::Clip clip = BendClip();
  Frame output;
  output.dqs_fallbacks = 7;
  EvaluateFrameJob job;
  job.output = &output;
  EXPECT_FALSE(job.Run());  // no rig
  job.rig = &rig;
  EXPECT_FALSE(job.Validate());  // neither a clip nor a pose
  job.clip = &clip;
  job.time = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(job.Validate());
  job.time = 0.25;
  const std::vector<Vec3> short_pose = {Vec3::Zero()};
  job.pose = short_pose;
  EXPECT_FALSE(job.Validate());  // one angle triple for two bones
  job.pose.reset();
  rig::Rig mismatched = rig;
  mismatched.weights = rig::SkinWeights::FromSparse(2, 1, {0, 1}, {1.0, 1.0});
  job.rig = &mismatched;
  job.options.skin = true;
  EXPECT_FALSE(job.Run());  // weights for 2 vertices, mesh of 1
  EXPECT_EQ(output.dqs_fallbacks, 7);
  job.rig = &rig;
  EXPECT_TRUE(job.Run());
  ExpectNear(output.xzx[0], Vec3(0, 22.5, 0));
}

// The float kernels (`eval --precision float`): transforms (tests/support/float_contract.h) and
// vertices within 1e-6 × the extent of the double frame, LBS and DQS, at
// several times, on the tests' dense rig with a root translation and bone translations and
// scales.
TEST(EvaluateFrame, TheFloatKernelsAreWithinTheirContractOfTheDoubleFrame) {
  const rig::Rig rig = WithScaleAxes(testing::MakeDenseRig(6, 40, 50, 2));
  animation::Clip clip;
  for (int b = 0; b < rig.skeleton.size(); ++b) {
    clip.tracks.push_back(
        {.bone = b,
         .keys = {{.time = 0, .xzx = Vec3(0, 0, 0)}, {.time = 1, .xzx = Vec3(40.0 * b, 70, -30)}}});
  }
  clip.root_translation = {{0, Vec3(0, 0, 0)}, {1, Vec3(2, -1, 0.5)}};
  AddTranslationsAndScales(rig, &clip);
  const FloatRig prepared = MakeFloatRig(rig);
  for (skinning::SkinningMethod method :
       {skinning::SkinningMethod::kLinearBlend, skinning::SkinningMethod::kDualQuaternion}) {
    for (double t : {0.0, 0.3, 0.75, 1.0}) {
      const Frame d = EvaluateFrame(rig, clip, t, {.skin = true, .method = method});
      const Frame f =
          EvaluateFrame(rig, clip, t, {.skin = true, .method = method, .float_kernels = true},
                        t < 0.5 ? &prepared : nullptr);
      EXPECT_LE(testing::TransformErrorPerExtent(rig.skeleton, d.transforms, f.transforms), 1e-6)
          << t;
      const double extent =
          std::max(d.positions[0].cwiseAbs().maxCoeff(), rig.mesh.vertices.cwiseAbs().maxCoeff());
      EXPECT_LE((f.positions[0] - d.positions[0]).cwiseAbs().maxCoeff() / extent, 1e-6) << t;
      EXPECT_EQ(f.dqs_fallbacks, d.dqs_fallbacks);
    }
  }
}

// The float contract's measure of f's transforms against d's (tests/support/float_contract.h).
double RelativeTransformError(const rig::Rig& rig, const Frame& d, const Frame& f) {
  return testing::TransformErrorPerExtent(rig.skeleton, d.transforms, f.transforms);
}

// Sampled from the compiled clip (float sampling, then the float kernels), in playback order with
// cursors and at random times without: the angles within the compiled tracks' contract of
// SampleClip, transforms and vertices within the float contract of the double frame.
TEST(EvaluateFrame, TheCompiledClipIsWithinTheContractOfTheDoubleFrame) {
  const rig::Rig rig = WithScaleAxes(testing::MakeDenseRig(6, 40, 50, 2));
  animation::Clip clip;
  for (int b = 0; b < rig.skeleton.size(); ++b) {
    clip.tracks.push_back({.bone = b,
                           .keys = {{.time = 0, .xzx = Vec3(0, 0, 0)},
                                    {.time = 0.6, .xzx = Vec3(-20, 35, 10.0 * b)},
                                    {.time = 1, .xzx = Vec3(40.0 * b, 70, -30)}}});
  }
  clip.root_translation = {{0, Vec3(0, 0, 0)}, {1, Vec3(2, -1, 0.5)}};
  AddTranslationsAndScales(rig, &clip);
  const FloatRig prepared = MakeFloatRig(rig);
  const animation::CompiledClip compiled(clip, rig.skeleton.size());
  animation::ClipCursors cursors;
  const FrameOptions options{.skin = true, .float_kernels = true};
  for (double t : {0.0, 0.1, 0.35, 0.6, 0.61, 0.9, 1.0, 0.2, 0.8}) {
    const Frame d = EvaluateFrame(rig, clip, t, {.skin = true});
    const Frame f =
        EvaluateFrame(rig, clip, compiled, t < 0.5 ? &cursors : nullptr, t, options, &prepared);
    EXPECT_EQ(cursors.size(), static_cast<size_t>(rig.skeleton.size()));
    double angle_error = 0;
    for (size_t b = 0; b < d.xzx.size(); ++b) {
      angle_error = std::max(angle_error, (f.xzx[b] - d.xzx[b]).cwiseAbs().maxCoeff());
    }
    EXPECT_LE(angle_error, 1e-6 * (1 + 40.0 * 5)) << t;
    EXPECT_EQ(f.root_translation, d.root_translation) << t;
    EXPECT_EQ(f.translations, d.translations) << t;
    EXPECT_EQ(f.scales, d.scales) << t;
    EXPECT_LE(RelativeTransformError(rig, d, f), 1e-6) << t;
    const double extent =
        std::max(d.positions[0].cwiseAbs().maxCoeff(), rig.mesh.vertices.cwiseAbs().maxCoeff());
    EXPECT_LE((f.positions[0] - d.positions[0]).cwiseAbs().maxCoeff() / extent, 1e-6) << t;
  }
}

// Keys wound many turns (a spinning root: thousands of degrees, never wrapped): the float path
// takes the whole turns out in double before rounding to float, so the transforms stay within
// the float contract, from a compiled clip and from a given pose; the angles written are within
// the compiled tracks' contract (1e-6 × (1° + the largest |key angle|)).
TEST(EvaluateFrame, AnglesOfManyTurnsStayWithinTheContract) {
  const rig::Rig rig = testing::MakeDenseRig(6, 40, 50, 2);
  animation::Clip clip;
  for (int b = 0; b < rig.skeleton.size(); ++b) {
    clip.tracks.push_back({.bone = b,
                           .keys = {{.time = 0, .xzx = Vec3(5000.3 + b, -7200.7, 3601.1)},
                                    {.time = 1, .xzx = Vec3(5470.9, -6830.2 - 90 * b, 3960.4)},
                                    {.time = 2, .xzx = Vec3(5020.1, -7150.6, 4299.8 + b)}}});
  }
  const FloatRig prepared = MakeFloatRig(rig);
  const animation::CompiledClip compiled(clip, rig.skeleton.size());
  animation::ClipCursors cursors;
  const FrameOptions options{.skin = true, .float_kernels = true};
  for (double t : {0.0, 0.37, 1.0, 1.61, 2.0}) {
    const Frame d = EvaluateFrame(rig, clip, t, {.skin = true});
    const Frame f = EvaluateFrame(rig, clip, compiled, &cursors, t, options, &prepared);
    const Frame p = EvaluatePose(rig, d.xzx, {}, options, &prepared);
    EXPECT_LE(RelativeTransformError(rig, d, f), 1e-6) << t;
    EXPECT_LE(RelativeTransformError(rig, d, p), 1e-6) << t;
    double angle_error = 0;
    for (size_t b = 0; b < d.xzx.size(); ++b) {
      angle_error = std::max(angle_error, (f.xzx[b] - d.xzx[b]).cwiseAbs().maxCoeff());
    }
    EXPECT_LE(angle_error, 1e-6 * (1 + 7200.7)) << t;
  }
}

// Quaternion tracks (Fox's clip, imported from glTF) go from their sampled quaternion straight
// to the rotation: at 201 times in playback order, transforms and vertices within the float
// contract of the double frame (which samples angles through RotationToEulerAngles and back).
TEST(EvaluateFrame, TheCompiledFoxClipIsWithinTheContractOfTheDoubleFrame) {
  const std::string path = "gltf/Fox/Fox.glb";
  MARIONETTE_REQUIRE_SHARED_DATA(path);
  Result<io::RigFile> file = edit::OpenRigFile(testing::SharedDataPath(path));
  ASSERT_TRUE(file.ok()) << file.error().message;
  const rig::Rig& rig = file->rig;
  const animation::Clip& clip = file->clip;
  const animation::CompiledClip compiled(clip, rig.skeleton.size());
  int quaternion_bones = 0;
  for (int b = 0; b < rig.skeleton.size(); ++b) quaternion_bones += compiled.quaternion(b);
  EXPECT_GT(quaternion_bones, 0);
  const FloatRig prepared = MakeFloatRig(rig);
  animation::ClipCursors cursors;
  double transforms = 0, positions = 0;
  for (int i = 0; i <= 200; ++i) {
    const double t = clip.StartTime() + i * (clip.EndTime() - clip.StartTime()) / 200;
    const Frame d = EvaluateFrame(rig, clip, t, {.skin = true});
    const Frame f = EvaluateFrame(rig, clip, compiled, &cursors, t,
                                  {.skin = true, .float_kernels = true}, &prepared);
    transforms = std::max(transforms, RelativeTransformError(rig, d, f));
    const double extent =
        std::max(d.positions[0].cwiseAbs().maxCoeff(), rig.mesh.vertices.cwiseAbs().maxCoeff());
    positions =
        std::max(positions, (f.positions[0] - d.positions[0]).cwiseAbs().maxCoeff() / extent);
  }
  std::printf("Fox, compiled clip: transforms %.3g, positions %.3g\n", transforms, positions);
  EXPECT_LE(transforms, 1e-6);
  EXPECT_LE(positions, 1e-6);
}

}  // namespace
}  // namespace marionette::frame
