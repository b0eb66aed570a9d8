#include "core/ik/held_rotations.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/kinematics/euler_angles_to_transform.h"
#include "core/kinematics/forward_kinematics.h"
#include "tests/support/rig_builders.h"

namespace marionette::ik {
namespace {

// A bent three-bone chain of length 3 with bone 2's rotation held as at `held` (degrees).
struct Case {
  rig::Skeleton skeleton = testing::MakeChain(3, 1.0);
  IkSetup setup;
  explicit Case(const std::vector<Vec3>& held) {
    setup.oriented = {2};
    setup.rotations = {kinematics::PosedTransforms(skeleton, held)[2].linear()};
  }
  Eigen::VectorXd Residual(const std::vector<Vec3>& xzx) const {
    return HeldRotationResiduals(skeleton, setup, kinematics::PosedTransforms(skeleton, xzx));
  }
};

TEST(HeldRotations, TheLeverIsTheBoneLengthOrATenthOfTheRig) {
  const rig::Skeleton chain = testing::MakeChain(3, 1.0);  // rest size 3
  EXPECT_DOUBLE_EQ(HeldRotationLever(chain, 1), 1.0);
  const rig::Skeleton tiny = testing::MakeChain(30, 0.01);  // rest size 0.3: a tenth is 0.03
  EXPECT_NEAR(HeldRotationLever(tiny, 5), 0.03, 1e-12);
}

TEST(HeldRotations, TheResidualIsTheRotationVectorTimesTheLever) {
  const std::vector<Vec3> held = {Vec3(10, 20, 0), Vec3(0, 30, 5), Vec3(-5, 10, 0)};
  const Case c(held);
  EXPECT_LE(c.Residual(held).norm(), 1e-12);
  // Turning the root's last twist by 7° turns every bone, bone 2 included, by 7° about the
  // root's x axis: a residual of 7° in radians times the lever (1), along that axis.
  std::vector<Vec3> turned = held;
  turned[0].z() += 7;
  const Eigen::VectorXd r = c.Residual(turned);
  EXPECT_NEAR(r.norm(), 7 * std::numbers::pi / 180, 1e-12);
  EXPECT_NEAR(std::abs(r.normalized().dot(Vec3::UnitX())), 1.0, 1e-12);
}

TEST(HeldRotations, TheJacobianMatchesFiniteDifferencesAtTheHeldPose) {
  const std::vector<Vec3> held = {Vec3(10, 20, -15), Vec3(5, 30, 5), Vec3(-5, 10, 20)};
  const Case c(held);
  const Eigen::MatrixXd j = HeldRotationJacobian(c.skeleton, c.setup, held,
                                                 kinematics::PosedTransforms(c.skeleton, held));
  ASSERT_EQ(j.rows(), 3);
  ASSERT_EQ(j.cols(), 9);
  const double h = 1e-6;  // degrees
  for (int col = 0; col < 9; ++col) {
    std::vector<Vec3> plus = held, minus = held;
    plus[static_cast<size_t>(col / 3)][col % 3] += h;
    minus[static_cast<size_t>(col / 3)][col % 3] -= h;
    const Eigen::VectorXd numeric = (c.Residual(plus) - c.Residual(minus)) / (2 * h);
    EXPECT_LE((j.col(col) - numeric).norm(), 1e-7) << "column " << col;
  }
}

}  // namespace
}  // namespace marionette::ik
