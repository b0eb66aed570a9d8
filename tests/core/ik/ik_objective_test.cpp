// IkObjective on a two-bone chain along +x (bones of length 1, tests/support MakeChain) with one
// handle on bone 1's tip: energies and gradients worked out by hand.
#include "core/ik/ik_objective.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/matchers.h"
#include "tests/support/rig_builders.h"

namespace marionette::ik {
namespace {

using testing::IsNearPoint;

constexpr double kDegree = M_PI / 180.0;

// The handle pulls bone 1's tip, at rest (2, 0, 0), to (0, 2, 0).
IkSetup PullTipUp(const rig::Skeleton& chain) {
  IkProblem problem;
  problem.handles.push_back({.bone = 1, .target = Vec3(0, 2, 0), .weight = 1.0, .chain = 0});
  return ResolveIkProblem(chain, problem, std::vector<Vec3>(2, Vec3::Zero()));
}

TEST(IkObjective, EnergyIsTheWeightedSquaredDistanceOfTheTips) {
  const rig::Skeleton chain = testing::MakeChain(2, 1.0);
  const IkSetup setup = PullTipUp(chain);
  const IkObjective objective(chain, setup);
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(6);
  ASSERT_EQ(objective.ResidualTips(theta).size(), 1u);
  EXPECT_THAT(objective.ResidualTips(theta)[0], IsNearPoint(Vec3(2, 0, 0), 1e-12));
  EXPECT_NEAR(objective.Energy(theta), 8.0, 1e-12);  // |(2, -2, 0)|^2
  theta[1] = 90;  // bone 0 bends 90° about z: the chain points up, onto the target
  EXPECT_THAT(objective.ResidualTips(theta)[0], IsNearPoint(Vec3(0, 2, 0), 1e-12));
  EXPECT_NEAR(objective.Energy(theta), 0.0, 1e-24);
  EXPECT_NEAR(objective.EnergyOfTips({Vec3(0, 2, 1)}), 1.0, 1e-15);
}

// At rest, bending bone 0 by θ2 moves the tip (2, 0, 0) along (0, 2, 0) per radian, so
// ∂E/∂θ2 = 2 (x − q) · (0, 2, 0) π/180 = 2 (2, −2, 0) · (0, 2, 0) π/180 = −8π/180 per degree;
// bone 1's bend moves it along (0, 1, 0): −4π/180. Twists (θ1, θ3) about x do not move it.
TEST(IkObjective, GradientAtRestMatchesTheHandDerivedValues) {
  const rig::Skeleton chain = testing::MakeChain(2, 1.0);
  const IkSetup setup = PullTipUp(chain);
  const IkObjective objective(chain, setup);
  const Eigen::VectorXd theta = Eigen::VectorXd::Zero(6);
  const Eigen::VectorXd gradient = objective.Gradient(theta, objective.Jacobian(theta));
  Eigen::VectorXd expected = Eigen::VectorXd::Zero(6);
  expected[1] = -8 * kDegree;
  expected[4] = -4 * kDegree;
  EXPECT_LT((gradient - expected).norm(), 1e-12) << gradient.transpose();
}

TEST(IkObjective, AnalyticJacobianMatchesFiniteDifferencesAwayFromRest) {
  const rig::Skeleton chain = testing::MakeChain(2, 1.0);
  const IkSetup setup = PullTipUp(chain);
  const IkObjective objective(chain, setup);
  Eigen::VectorXd theta(6);
  theta << 20, 35, -10, 5, -50, 15;
  const Eigen::MatrixXd analytic = objective.Jacobian(theta);
  const AffineList transforms = objective.last_transforms();  // of theta
  const Eigen::MatrixXd numeric = objective.FiniteDifferenceJacobian(theta, 1e-6);
  ASSERT_EQ(analytic.rows(), 3);
  ASSERT_EQ(analytic.cols(), 6);
  EXPECT_LT((analytic - numeric).cwiseAbs().maxCoeff(), 1e-7);
  EXPECT_LT((objective.JacobianFrom(theta, transforms) - analytic).norm(), 1e-15);
}

}  // namespace
}  // namespace marionette::ik
