#include "core/ik/straight_hinges.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <tuple>

#include "core/kinematics/forward_kinematics.h"
#include "core/kinematics/transformed_tips.h"
#include "tests/support/rig_builders.h"

namespace marionette::ik {
namespace {

// Two unit bones along +x from the origin; bone 1's twists locked, its bend in [lo, hi] degrees.
rig::Skeleton Limb(double lo, double hi, std::optional<Vec3> preferred = std::nullopt) {
  std::vector<rig::Bone> bones = {testing::MakeBone(-1, Vec3::Zero(), 1.0),
                                  testing::MakeBone(0, Vec3(1, 0, 0), 1.0)};
  bones[1].xzx_min = Vec3(0, lo, 0);
  bones[1].xzx_max = Vec3(0, hi, 0);
  bones[1].preferred_xzx = preferred;
  return std::move(rig::Skeleton::Create(std::move(bones), "limb").value());
}

struct Folded {
  HingeFolds folds;
  Vec3 tip;  // bone 1's tip after the fold
};

// Folds from `start` (#bones degrees) for bone 1's tip pulled to `target`.
Folded Fold(const rig::Skeleton& s, const Vec3& target,
            std::vector<Vec3> start = {Vec3::Zero(), Vec3::Zero()}) {
  IkProblem problem;
  problem.handles = {{1, target, 1.0}};
  const IkSetup setup = ResolveIkProblem(s, problem, start);
  const Eigen::VectorXd theta = FlattenAngles(start);
  Folded out;
  out.folds = FoldStraightHinges(s, setup, setup.lower, setup.upper, theta,
                                 kinematics::PosedTransforms(s, start));
  out.tip = kinematics::TransformedTips(
      s, kinematics::PosedTransforms(s, UnflattenAngles(out.folds.theta)))[1];
  return out;
}

TEST(StraightHinges, AStraightHingeOnItsStopFoldsIntoItsRangeAndTheTipLandsOnTheTarget) {
  const Vec3 target(1.2, 0.5, 0.3);  // 1.33 from the root joint: inside the reach of 2
  const double d = target.norm();
  // Interior angle γ with cos γ = (1 + 1 − d²) / 2: the bend from straight is 180° − γ.
  const double bend = 180 - std::acos((2 - d * d) / 2) * 180 / std::numbers::pi;
  for (const auto& [lo, hi, sign] : {std::tuple{0.0, 150.0, 1.0}, std::tuple{-150.0, 0.0, -1.0}}) {
    const Folded f = Fold(Limb(lo, hi), target);
    EXPECT_NEAR(f.folds.theta[4], sign * bend, 1e-9) << lo << ".." << hi;
    EXPECT_LE((f.tip - target).norm(), 1e-9) << lo << ".." << hi;
    ASSERT_EQ(f.folds.held.size(), 1u);
    EXPECT_EQ(f.folds.held[0].first, 4);
    EXPECT_EQ(f.folds.held[0].second, sign);
  }
}

TEST(StraightHinges, APreferredBendPicksTheSideOfAHingeFreeBothWays) {
  const Vec3 target(1.0, -0.4, 0.9);
  for (const double sign : {1.0, -1.0}) {
    const Folded f = Fold(Limb(-150, 150, Vec3(0, sign * 90, 0)), target);
    EXPECT_GT(sign * f.folds.theta[4], 10.0);
    EXPECT_LE((f.tip - target).norm(), 1e-9);
  }
  // Without a preference, a hinge free both ways is left to the gradient.
  EXPECT_TRUE(Fold(Limb(-150, 150), target).folds.held.empty());
}

TEST(StraightHinges, NothingFoldsForATargetOutsideTheReachOrAnAlreadyFoldedHinge) {
  const Folded far = Fold(Limb(0, 150), Vec3(1.5, 1.5, 0));  // 2.12 away
  EXPECT_EQ(far.folds.theta, Eigen::VectorXd::Zero(6));
  EXPECT_TRUE(far.folds.held.empty());
  const Folded bent =
      Fold(Limb(0, 150, Vec3(0, 90, 0)), Vec3(1.0, 0.2, 0), {Vec3::Zero(), Vec3(0, 40, 0)});
  EXPECT_EQ(bent.folds.theta[4], 40.0);  // already on the folding side: the gradient goes on
  EXPECT_TRUE(bent.folds.held.empty());
}

TEST(StraightHinges, TheFoldStaysWithinTheSolvesBounds) {
  const rig::Skeleton s = Limb(0, 150);
  IkProblem problem;
  problem.handles = {{1, Vec3(0.8, 0.3, 0), 1.0}};
  const std::vector<Vec3> start = {Vec3::Zero(), Vec3::Zero()};
  const IkSetup setup = ResolveIkProblem(s, problem, start);
  // A drag's cap: no channel more than 10° from the start.
  const Eigen::VectorXd lower = setup.lower.cwiseMax(Eigen::VectorXd::Constant(6, -10));
  const Eigen::VectorXd upper = setup.upper.cwiseMin(Eigen::VectorXd::Constant(6, 10));
  const HingeFolds f = FoldStraightHinges(s, setup, lower, upper, FlattenAngles(start),
                                          kinematics::PosedTransforms(s, start));
  EXPECT_EQ(f.theta[4], 10.0);
  EXPECT_LE(f.theta.cwiseAbs().maxCoeff(), 10.0);
}

}  // namespace
}  // namespace marionette::ik
