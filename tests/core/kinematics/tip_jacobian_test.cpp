#include "core/kinematics/tip_jacobian.h"

#include <gtest/gtest.h>

#include <random>

#include "core/ik/ik_objective.h"
#include "core/io/seed_rig_reader.h"
#include "core/kinematics/forward_kinematics.h"
#include "tests/support/rig_builders.h"
#include "tests/support/test_data.h"

namespace marionette::kinematics {
namespace {

// Central differences with h = 1e-4 degrees: truncation error ~h², far below 1e-6 relative.
Eigen::MatrixXd CentralDifferenceJacobian(const rig::Skeleton& s, std::vector<Vec3> xzx,
                                          const std::vector<int>& tips) {
  const double h = 1e-4;
  Eigen::MatrixXd j(3 * static_cast<Eigen::Index>(tips.size()), 3 * s.size());
  auto tips_at = [&](const std::vector<Vec3>& angles) {
    AffineList t;
    ForwardKinematics(s, PoseFromEulerAngles(angles), &t);
    Eigen::VectorXd x(3 * static_cast<Eigen::Index>(tips.size()));
    for (size_t k = 0; k < tips.size(); ++k) {
      const rig::Bone& b = s.bone(tips[k]);
      x.segment<3>(3 * static_cast<Eigen::Index>(k)) =
          t[static_cast<size_t>(tips[k])] * (b.rest_T * Vec3(b.length, 0, 0));
    }
    return x;
  };
  for (int i = 0; i < s.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      std::vector<Vec3> plus = xzx, minus = xzx;
      plus[static_cast<size_t>(i)][c] += h;
      minus[static_cast<size_t>(i)][c] -= h;
      j.col(3 * i + c) = (tips_at(plus) - tips_at(minus)) / (2 * h);
    }
  }
  return j;
}

std::vector<Vec3> RandomAngles(int n, std::mt19937* rng) {
  std::uniform_real_distribution<double> angle(-170, 170);
  std::vector<Vec3> xzx(static_cast<size_t>(n));
  for (Vec3& a : xzx) a = Vec3(angle(*rng), angle(*rng), angle(*rng));
  return xzx;
}

void ExpectJacobianMatches(const rig::Skeleton& s, const std::vector<Vec3>& xzx) {
  std::vector<int> all(static_cast<size_t>(s.size()));
  for (int i = 0; i < s.size(); ++i) all[static_cast<size_t>(i)] = i;
  AffineList t;
  ForwardKinematics(s, PoseFromEulerAngles(xzx), &t);
  Eigen::MatrixXd analytic;
  TipJacobian(s, xzx, t, all, &analytic);
  const Eigen::MatrixXd numeric = CentralDifferenceJacobian(s, xzx, all);
  EXPECT_LE((analytic - numeric).norm(), 1e-6 * numeric.norm() + 1e-14)
      << "relative error " << (analytic - numeric).norm() / numeric.norm();
}

TEST(TipJacobian, SingleBoneBendByHand) {
  // One bone of length 2 along x at rest: ∂tip/∂θ2 = (π/180) e_z × (2,0,0) = (0, 2π/180, 0);
  // twists do not move its own tip.
  const rig::Skeleton s = testing::MakeChain(1, 2.0);
  AffineList t;
  const std::vector<Vec3> rest = {Vec3::Zero()};
  ForwardKinematics(s, PoseFromEulerAngles(rest), &t);
  Eigen::MatrixXd j;
  TipJacobian(s, rest, t, std::vector<int>{0}, &j);
  EXPECT_NEAR((j.col(1) - Vec3(0, 2 * std::numbers::pi / 180, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR(j.col(0).norm() + j.col(2).norm(), 0, 1e-15);
}

TEST(TipJacobian, MatchesFiniteDifferencesOnAGeneratedChain) {
  std::mt19937 rng(21);
  const rig::Skeleton chain = testing::MakeChain(6, 0.4);
  for (int trial = 0; trial < 20; ++trial) ExpectJacobianMatches(chain, RandomAngles(6, &rng));
}

TEST(TipJacobian, MatchesFiniteDifferencesOnEverySeedRigInRandomPoses) {
  std::mt19937 rng(23);
  int rigs = 0;
  for (const char* name : {"robot-arm", "ikea-lamp", "beast"}) {
    const std::string path = std::string("seed-rigs/") + name + ".json";
    if (!testing::HasSharedData(path)) continue;
    const io::RigFile seed = io::ReadSeedRig(testing::SharedDataPath(path)).value();
    for (int trial = 0; trial < 20; ++trial) {
      ExpectJacobianMatches(seed.rig.skeleton, RandomAngles(seed.rig.skeleton.size(), &rng));
    }
    ++rigs;
  }
  if (rigs == 0) GTEST_SKIP() << "shared seed rigs not found";
}

TEST(TipJacobian, EqualsTheSeedSolversForwardDifferenceJacobian) {
  // The lecture's forward differences (h = 1e-7 degrees) agree with the analytic J to 1e-6.
  std::mt19937 rng(29);
  const rig::Skeleton chain = testing::MakeChain(5, 0.5);
  ik::IkProblem problem;
  problem.handles = {{4, Vec3(1, 1, 0), 1.0}, {2, Vec3(0, 1, 1), 1.0}};
  const std::vector<Vec3> xzx = RandomAngles(5, &rng);
  const ik::IkSetup setup = ik::ResolveIkProblem(chain, problem, xzx);
  const ik::IkObjective objective(chain, setup);
  const Eigen::VectorXd theta = ik::FlattenAngles(xzx);
  const Eigen::MatrixXd analytic = objective.Jacobian(theta);
  const Eigen::MatrixXd forward = objective.FiniteDifferenceJacobian(theta, 1e-7);
  EXPECT_LE((analytic - forward).norm(), 1e-6 * analytic.norm());
}

}  // namespace
}  // namespace marionette::kinematics
