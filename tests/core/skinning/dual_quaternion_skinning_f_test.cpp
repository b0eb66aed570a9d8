#include "core/skinning/dual_quaternion_skinning_f.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/skinning/dual_quaternion_skinning.h"
#include "core/skinning/linear_blend_skinning_f.h"
#include "tests/support/float_contract.h"

namespace marionette::skinning {
namespace {

Affine TurnAboutX(double degrees) {
  Affine t = Affine::Identity();
  t.linear() = Eigen::AngleAxisd(degrees * M_PI / 180, Vec3::UnitX()).toRotationMatrix();
  return t;
}

// Half on the identity, half on a 180° twist about x: DQS turns (0, 1, 0) by 90° to (0, 0, 1),
// keeping its length 1 (LBS would collapse it to the axis: the candy wrapper).
TEST(DualQuaternionSkinningF, AHalfTwistBlendsToAQuarterTurnAndKeepsTheLength) {
  MatX3d rest(1, 3), normals(1, 3);
  rest << 0, 1, 0;
  normals << 0, 1, 0;
  const rig::SkinWeights w = rig::SkinWeights::FromSparse(1, 2, {0, 1}, {0.5, 0.5});
  MatX3f p, n;
  EXPECT_EQ(DualQuaternionSkinningF(PackSkin(rest, normals, w),
                                    ToAffineF({Affine::Identity(), TurnAboutX(179.999)}), &p, &n),
            0);
  EXPECT_NEAR(p.row(0).norm(), 1.0f, 1e-6);
  EXPECT_NEAR(std::abs(p(0, 2)), 1.0f, 1e-4);  // 89.9995°
  EXPECT_NEAR(n.row(0).norm(), 1.0f, 1e-6);
}

// Antipodal quaternions (a turn of +170° and one of −170°, 20° apart the short way): the blend
// takes the short way, as the double kernel does.
TEST(DualQuaternionSkinningF, OppositeHemispheresBlendTheShortWay) {
  MatX3d rest(1, 3), normals(0, 3);
  rest << 0, 1, 0;
  const rig::SkinWeights w = rig::SkinWeights::FromSparse(1, 2, {0, 1}, {0.5, 0.5});
  const AffineList t = {TurnAboutX(170), TurnAboutX(-170)};
  MatX3d p;
  MatX3d unused;
  DualQuaternionSkinning(rest, normals, w, t, &p, &unused);
  MatX3f pf, nf;
  DualQuaternionSkinningF(PackSkin(rest, normals, w), ToAffineF(t), &pf, &nf);
  EXPECT_NEAR(pf(0, 1), -1.0f, 1e-6);  // 180°: the midpoint of the short way
  EXPECT_LE(testing::PositionErrorPerExtent(rest, p, pf), 1e-6);
}

// A weighted bone that scales falls back to LBS, counted, with the LBS kernel's result.
TEST(DualQuaternionSkinningF, AVertexOnAScaledBoneFallsBackToLinearBlendSkinning) {
  MatX3d rest(2, 3), normals(2, 3);
  rest << 1, 2, 3, 0, 1, 0;
  normals << 0, 0, 1, 0, 1, 0;
  Affine scaled = Affine::Identity();
  scaled.linear() *= 2;
  const rig::SkinWeights w = rig::SkinWeights::FromSparse(2, 1, {1, 0}, {1, 1});
  const PackedSkin skin = PackSkin(rest, normals, w);
  const AffineFList t = ToAffineF({TurnAboutX(30), scaled});
  MatX3f p, n, lbs_p, lbs_n;
  EXPECT_EQ(DualQuaternionSkinningF(skin, t, &p, &n), 1);
  LinearBlendSkinningF(skin, t, &lbs_p, &lbs_n);
  EXPECT_EQ(p.row(0), lbs_p.row(0));
  EXPECT_EQ(n.row(0), lbs_n.row(0));
  EXPECT_NEAR(p(0, 2), 6.0f, 1e-6);
}

// Random rigid poses on random meshes of 0 to 6 influences: within the double kernel's contract.
TEST(DualQuaternionSkinningF, MatchesTheDoubleKernelWithinItsContract) {
  const int count = 800, bone_count = 20;
  std::vector<int32_t> bones;
  std::vector<double> weights;
  for (int v = 0; v < count; ++v) {
    for (int k = 0; k < 6; ++k) {
      bones.push_back((v * 5 + k * 7) % bone_count);
      weights.push_back(k < v % 7 ? 0.1 + 0.15 * k : 0.0);
    }
  }
  const rig::SkinWeights w = rig::SkinWeights::FromSparse(count, 6, bones, weights);
  const MatX3d rest = 2 * MatX3d::Random(count, 3);
  MatX3d normals = MatX3d::Random(count, 3);
  normals.rowwise().normalize();
  AffineList t;
  for (int b = 0; b < bone_count; ++b) {
    Affine a = Affine::Identity();
    a.linear() =
        Eigen::AngleAxisd(3.0 * b / bone_count, Vec3::Random().normalized()).toRotationMatrix();
    a.translation() = Vec3::Random();
    t.push_back(a);
  }
  MatX3d p, n;
  MatX3f pf, nf;
  const int fallbacks = DualQuaternionSkinning(rest, normals, w, t, &p, &n);
  EXPECT_EQ(DualQuaternionSkinningF(PackSkin(rest, normals, w), ToAffineF(t), &pf, &nf), fallbacks);
  EXPECT_LE(testing::PositionErrorPerExtent(rest, p, pf), 1e-6);
  EXPECT_LE((nf.cast<double>() - n).cwiseAbs().maxCoeff(), 1e-6);
}

}  // namespace
}  // namespace marionette::skinning
