// EvaluateFrame on a two-bone chain along +x (tests/support MakeChain, bones of length 1): the
// values are worked out by hand.
#include "core/frame/evaluate_frame.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/frame/float_rig.h"
#include "tests/support/dense_rig.h"
#include "tests/support/rig_builders.h"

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
  const Frame frame = EvaluatePose(ChainWithTipVertex(), pose, Vec3(1, 0, 0), {.skin = true});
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

// The float kernels (`eval --precision float`): transforms within 1e-6 × (1 + the largest
// translation) and vertices within 1e-6 × the extent of the double frame, LBS and DQS, at
// several times, on the tests' dense rig with a root translation.
TEST(EvaluateFrame, TheFloatKernelsAreWithinTheirContractOfTheDoubleFrame) {
  const rig::Rig rig = testing::MakeDenseRig(6, 40, 50, 2);
  animation::Clip clip;
  for (int b = 0; b < rig.skeleton.size(); ++b) {
    clip.tracks.push_back(
        {.bone = b,
         .keys = {{.time = 0, .xzx = Vec3(0, 0, 0)}, {.time = 1, .xzx = Vec3(40.0 * b, 70, -30)}}});
  }
  clip.root_translation = {{0, Vec3(0, 0, 0)}, {1, Vec3(2, -1, 0.5)}};
  const FloatRig prepared = MakeFloatRig(rig);
  for (skinning::SkinningMethod method :
       {skinning::SkinningMethod::kLinearBlend, skinning::SkinningMethod::kDualQuaternion}) {
    for (double t : {0.0, 0.3, 0.75, 1.0}) {
      const Frame d = EvaluateFrame(rig, clip, t, {.skin = true, .method = method});
      const Frame f =
          EvaluateFrame(rig, clip, t, {.skin = true, .method = method, .float_kernels = true},
                        t < 0.5 ? &prepared : nullptr);
      double scale = 1, transform_error = 0;
      for (size_t i = 0; i < d.transforms.size(); ++i) {
        scale = std::max(scale, 1 + d.transforms[i].translation().cwiseAbs().maxCoeff());
        transform_error =
            std::max(transform_error,
                     (f.transforms[i].matrix() - d.transforms[i].matrix()).cwiseAbs().maxCoeff());
      }
      EXPECT_LE(transform_error / scale, 1e-6) << t;
      const double extent =
          std::max(d.positions[0].cwiseAbs().maxCoeff(), rig.mesh.vertices.cwiseAbs().maxCoeff());
      EXPECT_LE((f.positions[0] - d.positions[0]).cwiseAbs().maxCoeff() / extent, 1e-6) << t;
      EXPECT_EQ(f.dqs_fallbacks, d.dqs_fallbacks);
    }
  }
}

}  // namespace
}  // namespace marionette::frame
