// What SolveFast promises on every problem, checked where the IK soak (docs/RELIABILITY.md,
// "IK soak") found it broken: the result is never worse than the start in energy, and the
// energy it reports is the energy of the pose it returns. The soak problems are rebuilt from
// their index (tests/support/random_ik_problem.h), solved without a time budget so the solve is
// the same on every run (its path can differ with the compiler's rounding).
#include <gtest/gtest.h>

#include <vector>

#include "core/ik/fast_solver.h"
#include "core/ik/held_rotations.h"
#include "core/ik/ik_objective.h"
#include "tests/support/random_ik_problem.h"
#include "tests/support/rig_builders.h"

namespace marionette::ik {
namespace {

// E as the solver evaluates it at xzx (#bones degrees): tips plus held rotations, rig units².
double SolverEnergy(const rig::Skeleton& s, const IkProblem& problem,
                    const std::vector<Vec3>& start, const std::vector<Vec3>& xzx) {
  const IkSetup setup = ResolveIkProblem(s, problem, start);
  const IkObjective objective(s, setup);
  const double tips = objective.EnergyOfTips(objective.ResidualTips(FlattenAngles(xzx)));
  return tips + HeldRotationResiduals(s, setup, objective.last_transforms()).squaredNorm();
}

// A shoulder that cannot move (bone 0, along +x from the origin, length 1) and an elbow straight
// on its stop (bone 1, length 1, bend θ2 in [0°, 150°], twists locked).
rig::Skeleton ArmWithALockedShoulder() {
  std::vector<rig::Bone> bones = {testing::MakeBone(-1, Vec3::Zero(), 1.0),
                                  testing::MakeBone(0, Vec3(1, 0, 0), 1.0)};
  bones[0].xzx_min = bones[0].xzx_max = Vec3::Zero();
  bones[1].xzx_min = Vec3::Zero();
  bones[1].xzx_max = Vec3(0, 150, 0);
  return std::move(rig::Skeleton::Create(bones, "arm").value());
}

TEST(FastSolverGuarantees, AFoldThatLeavesTheTipFartherIsNotReturned) {
  // The target (1.5, 0, 0) lies on the arm's line inside its reach, so the elbow is folded by
  // two-bone IK to 82.8° (reach 1.5); the locked shoulder cannot re-aim the tip at the target,
  // which leaves it at (1.125, 0.992, 0), E = 1.125 against 0.25 when straight, and the fold is
  // kept for the solve. A drag frame (no restarts) used to return that folded pose.
  const rig::Skeleton arm = ArmWithALockedShoulder();
  IkProblem problem;
  problem.handles = {{1, Vec3(1.5, 0, 0), 1.0}};
  const std::vector<Vec3> start(2, Vec3::Zero());
  FastSolverOptions drag_frame;
  drag_frame.max_restarts = 0;
  const IkResult result = SolveFast(arm, problem, start, drag_frame);
  EXPECT_EQ(result.xzx, start);
  EXPECT_EQ(result.energy, 0.25);  // (2 − 1.5)²
  EXPECT_EQ(result.stop_reason, StopReason::kLimit);
}

TEST(FastSolverGuarantees, SoakProblem606EndsNoWorseThanItsStart) {
  // 3 bones, targets 1e6 rig sizes away, at the root and a denormal offset from a tip; no
  // restarts. A fold raised E by 7e-3 (of 1.6e10) and no step could take it back.
  testing::RandomIkProblem p = testing::MakeRandomIkProblem(606, 0);
  ASSERT_EQ(p.skeleton.size(), 3);
  ASSERT_EQ(p.options.max_restarts, 0);
  const IkResult result = SolveFast(p.skeleton, p.problem, p.start, p.options);
  const double start_energy = SolverEnergy(p.skeleton, p.problem, p.start, p.start);
  EXPECT_LE(result.energy, start_energy);
  EXPECT_EQ(result.energy, SolverEnergy(p.skeleton, p.problem, p.start, result.xzx));
}

TEST(FastSolverGuarantees, SoakProblem228ReportsTheEnergyOfItsPose) {
  // 145 bones, 5 handles and 2 pins, without restarts. A step that found no decrease used to
  // leave its re-split twists (θ3 = φ, θ1 = (θ1 + θ3) − φ of a straight joint, the same rotation
  // only to rounding) in the pose while the energy stayed the one from before: near 1e-28, the
  // reported energy was about half that of the returned pose.
  testing::RandomIkProblem p = testing::MakeRandomIkProblem(228, 0);
  ASSERT_EQ(p.skeleton.size(), 145);
  p.options.max_restarts = 0;
  const IkResult result = SolveFast(p.skeleton, p.problem, p.start, p.options);
  EXPECT_EQ(result.energy, SolverEnergy(p.skeleton, p.problem, p.start, result.xzx));
}

}  // namespace
}  // namespace marionette::ik
