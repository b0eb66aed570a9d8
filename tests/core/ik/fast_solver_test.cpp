#include "core/ik/fast_solver.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "core/io/seed_rig_reader.h"
#include "core/kinematics/forward_kinematics.h"
#include "core/kinematics/transformed_tips.h"
#include "tests/support/rig_builders.h"
#include "tests/support/test_data.h"

namespace marionette::ik {
namespace {

std::vector<Vec3> TipsOf(const rig::Skeleton& s, const std::vector<Vec3>& xzx) {
  AffineList t;
  kinematics::ForwardKinematics(s, kinematics::PoseFromEulerAngles(xzx), &t);
  return kinematics::TransformedTips(s, t);
}

std::vector<Vec3> RandomInLimitPose(const rig::Skeleton& s, std::mt19937* rng) {
  std::vector<Vec3> xzx(static_cast<size_t>(s.size()));
  for (int i = 0; i < s.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      // Free channels of the seed rigs have huge limits; draw those in [−180, 180].
      const double lo = std::max(s.bone(i).xzx_min[c], -180.0);
      const double hi = std::min(s.bone(i).xzx_max[c], 180.0);
      xzx[static_cast<size_t>(i)][c] = std::uniform_real_distribution<double>(lo, hi)(*rng);
    }
  }
  return xzx;
}

void ExpectWithinLimits(const rig::Skeleton& s, const std::vector<Vec3>& xzx) {
  for (int i = 0; i < s.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      const double v = xzx[static_cast<size_t>(i)][c];
      ASSERT_TRUE(std::isfinite(v));
      ASSERT_GE(v, s.bone(i).xzx_min[c]) << "bone " << i << " channel " << c;
      ASSERT_LE(v, s.bone(i).xzx_max[c]) << "bone " << i << " channel " << c;
    }
  }
}

double WorstError(const rig::Skeleton& s, const IkProblem& p, const std::vector<Vec3>& xzx) {
  const std::vector<Vec3> tips = TipsOf(s, xzx);
  double worst = 0;
  for (const IkHandle& h : p.handles) {
    worst = std::max(worst, (tips[static_cast<size_t>(h.bone)] - h.target).norm());
  }
  return worst;
}

// Targets from FK of random in-limit poses on the rig's handle bones; solved from rest and from
// a warm start (a nearby pose). Returns the fraction within 1e-6 × rig size.
double ReachableSuccessRate(const rig::Skeleton& s, const std::vector<int>& handle_bones, bool warm,
                            int trials, std::mt19937* rng) {
  const double tolerance = 1e-6 * s.RestSize();
  int reached = 0;
  FastSolverOptions options;
  options.max_iterations = 100;
  for (int trial = 0; trial < trials; ++trial) {
    const std::vector<Vec3> goal = RandomInLimitPose(s, rng);
    const std::vector<Vec3> goal_tips = TipsOf(s, goal);
    IkProblem problem;
    for (int b : handle_bones) problem.handles.push_back({b, goal_tips[static_cast<size_t>(b)], 1});
    std::vector<Vec3> start(static_cast<size_t>(s.size()), Vec3::Zero());
    if (warm) {
      // A warm start near the answer: the goal pose blended 70% toward rest.
      for (size_t i = 0; i < start.size(); ++i) start[i] = 0.3 * goal[i];
    }
    const IkResult result = SolveFast(s, problem, start, options);
    ExpectWithinLimits(s, result.xzx);
    reached += WorstError(s, problem, result.xzx) <= tolerance;
  }
  return static_cast<double>(reached) / trials;
}

TEST(FastSolver, ReachesReachableTargetsOnEverySeedRig) {
  std::mt19937 rng(31);
  int rigs = 0;
  for (const char* name : {"robot-arm", "ikea-lamp", "beast"}) {
    const std::string path = std::string("seed-rigs/") + name + ".json";
    if (!testing::HasSharedData(path)) continue;
    const io::RigFile seed = io::ReadSeedRig(testing::SharedDataPath(path)).value();
    std::vector<int> handles = rig::HandleBones(seed.ik_handles);
    if (handles.empty()) handles = {seed.rig.skeleton.size() - 1};  // robot-arm: its last bone
    for (bool warm : {false, true}) {
      const double rate = ReachableSuccessRate(seed.rig.skeleton, handles, warm, 1000, &rng);
      EXPECT_GE(rate, 0.99) << name << (warm ? " warm" : " from rest");
      std::printf("%s %s: %.1f%% of 1000 reached\n", name, warm ? "warm start" : "from rest",
                  100 * rate);
    }
    ++rigs;
  }
  if (rigs == 0) GTEST_SKIP() << "shared seed rigs not found";
}

// Four handles at once (hands and feet) on the generated T-pose humanoid of the IK benchmark.
TEST(FastSolver, ReachesFourLimbTargetsOnTheTPoseHumanoid) {
  std::mt19937 rng(47);
  const rig::Skeleton humanoid = testing::MakeTPoseHumanoid();
  ASSERT_EQ(humanoid.size(), 22);
  std::vector<int> handles;
  for (const char* bone : {"hand_l", "hand_r", "foot_l", "foot_r"}) {
    handles.push_back(humanoid.FindBone(bone));
    ASSERT_GE(handles.back(), 0) << bone;
  }
  const double rate = ReachableSuccessRate(humanoid, handles, false, 200, &rng);
  EXPECT_GE(rate, 0.95);
  std::printf("humanoid, four handles from rest: %.1f%% of 200 reached\n", 100 * rate);
}

TEST(FastSolver, SwingsAStraightBoneOutOfItsBendPlane) {
  // One bone along +x at rest (θ2 = 0): the target (0.6, 0, 0.8) lies out of its xy bend plane,
  // where the gradient of θ2 (and of θ1, θ3) is exactly zero.
  const rig::Skeleton bone = testing::MakeChain(1, 1.0);
  IkProblem problem;
  problem.handles = {{0, Vec3(0.6, 0, 0.8), 1.0}};
  const IkResult result = SolveFast(bone, problem, {Vec3::Zero()});
  EXPECT_EQ(result.stop_reason, StopReason::kConverged);
  EXPECT_LE(WorstError(bone, problem, result.xzx), 1e-6);
  // A two-bone arm at rest reaching out of its plane with its second tip.
  const rig::Skeleton arm = testing::MakeChain(2, 1.0);
  problem.handles = {{1, Vec3(1, 0.5, 1.2), 1.0}};
  const IkResult arm_result = SolveFast(arm, problem, {Vec3::Zero(), Vec3::Zero()});
  EXPECT_EQ(arm_result.stop_reason, StopReason::kConverged);
  EXPECT_LE(WorstError(arm, problem, arm_result.xzx), 1e-6);
}

TEST(FastSolver, UnreachableTargetSettlesWithMonotoneEnergyAndBoundedSteps) {
  const rig::Skeleton arm = testing::MakeChain(3, 1.0);  // reach 3
  IkProblem problem;
  problem.handles = {{2, Vec3(0, 10, 0), 1.0}};
  std::vector<Vec3> pose(3, Vec3(0, 10, 0));
  double previous = std::numeric_limits<double>::infinity();
  for (int step = 1; step <= 60; ++step) {
    FastSolverOptions one;
    one.max_iterations = 1;
    const IkResult r = SolveFast(arm, problem, pose, one);
    EXPECT_LE(r.energy, previous);
    for (size_t i = 0; i < 3; ++i)
      EXPECT_LE((r.xzx[i] - pose[i]).cwiseAbs().maxCoeff(), 30.0 + 1e-9);
    previous = r.energy;
    pose = r.xzx;
  }
  // Fully stretched toward the target: the tip is at distance 3 from the root along +y.
  EXPECT_NEAR(TipsOf(arm, pose)[2].y(), 3.0, 1e-4);
  const IkResult settled = SolveFast(arm, problem, pose);
  EXPECT_NE(settled.stop_reason, StopReason::kBudget);
  EXPECT_NEAR(settled.energy, 49.0, 1e-6);  // (10 − 3)²
}

TEST(FastSolver, DragAlongAPathHasNoJumps) {
  // 120 frames: a target moving on a circle within reach; each frame warm-starts from the last.
  const rig::Skeleton arm = testing::MakeChain(3, 1.0);
  Vec3 previous_target(2.4, 0.9, 0);  // the path at frame 0; the drag starts there
  IkProblem grab;
  grab.handles = {{2, previous_target, 1.0}};
  std::vector<Vec3> pose = SolveFast(arm, grab, std::vector<Vec3>(3, Vec3(0, 20, 0))).xzx;
  Vec3 previous_tip = TipsOf(arm, pose)[2];
  ASSERT_LE((previous_tip - previous_target).norm(), 1e-6 * arm.RestSize());
  for (int frame = 0; frame < 120; ++frame) {
    const double a = 2 * std::numbers::pi * frame / 120.0;
    const Vec3 target(1.8 + 0.6 * std::cos(a), 0.9 + 0.6 * std::sin(a), 0.3 * std::sin(2 * a));
    IkProblem problem;
    problem.handles = {{2, target, 1.0}};
    FastSolverOptions options;
    options.max_iterations = 20;
    const IkResult r = SolveFast(arm, problem, pose, options);
    const Vec3 tip = TipsOf(arm, r.xzx)[2];
    const double target_motion = (target - previous_target).norm();
    EXPECT_LE((tip - previous_tip).norm(), 2 * target_motion + 1e-6) << "frame " << frame;
    double largest_angle_change = 0;
    for (size_t i = 0; i < 3; ++i) {
      largest_angle_change =
          std::max(largest_angle_change, (r.xzx[i] - pose[i]).cwiseAbs().maxCoeff());
    }
    EXPECT_LE(largest_angle_change, 20.0) << "frame " << frame;
    pose = r.xzx;
    previous_tip = tip;
    previous_target = target;
  }
}

TEST(FastSolver, PinsHoldAndLockedBonesKeepTheirAngles) {
  const rig::Skeleton arm = testing::MakeChain(4, 1.0);
  const std::vector<Vec3> start = {Vec3(0, 10, 0), Vec3(0, 10, 0), Vec3(0, 10, 0), Vec3(0, 10, 0)};
  const std::vector<Vec3> start_tips = TipsOf(arm, start);
  IkProblem problem;
  problem.handles = {{3, start_tips[3] + Vec3(-0.4, -0.1, 0.3), 1.0}};  // within reach of tip 1
  problem.pins = {{1}};
  problem.locked_bones = {0};
  const IkResult r = SolveFast(arm, problem, start);
  EXPECT_EQ(r.xzx[0], start[0]);
  EXPECT_LE((TipsOf(arm, r.xzx)[1] - start_tips[1]).norm(), 1e-6 * arm.RestSize());
  EXPECT_LE(WorstError(arm, problem, r.xzx), 1e-6 * arm.RestSize());
}

TEST(FastSolver, LimitsAreNeverViolatedAndHeldJointsReportLimit) {
  rig::Skeleton hinge = [] {
    std::vector<rig::Bone> bones = {testing::MakeBone(-1, Vec3::Zero(), 1.0)};
    bones[0].xzx_min = Vec3(0, -30, 0);
    bones[0].xzx_max = Vec3(0, 45, 0);
    return std::move(rig::Skeleton::Create(bones, "hinge").value());
  }();
  IkProblem problem;
  problem.handles = {{0, Vec3(0, 1, 0), 1.0}};  // wants θ2 = 90°, the limit is 45°
  const IkResult r = SolveFast(hinge, problem, {Vec3::Zero()});
  EXPECT_EQ(r.stop_reason, StopReason::kLimit);
  EXPECT_NEAR(r.xzx[0].y(), 45.0, 1e-9);
  ExpectWithinLimits(hinge, r.xzx);
}

// A hinge that bends ±170°: from +160° a target at −160° is 40° away past the stop, and the
// gradient pushes into the +170° stop. A capped drag stuck there slides the other way round,
// at most the cap per call, until it reaches; without the reach search it stays on the stop.
TEST(FastSolver, ACappedDragStuckOnAStopSlidesToAPoseThatReaches) {
  rig::Skeleton hinge = [] {
    std::vector<rig::Bone> bones = {testing::MakeBone(-1, Vec3::Zero(), 1.0)};
    bones[0].xzx_min = Vec3(0, -170, 0);
    bones[0].xzx_max = Vec3(0, 170, 0);
    return std::move(rig::Skeleton::Create(bones, "hinge").value());
  }();
  IkProblem problem;
  problem.handles = {{0, TipsOf(hinge, {Vec3(0, -160, 0)})[0], 1.0}};
  FastSolverOptions drag;
  drag.max_restarts = 0;
  drag.max_change_degrees = 10;
  std::vector<Vec3> pose = {Vec3(0, 160, 0)};
  double largest = 0;
  int calls = 0;
  IkResult r;
  do {
    r = SolveFast(hinge, problem, pose, drag);
    largest = std::max(largest, std::abs(r.xzx[0].y() - pose[0].y()));
    pose = r.xzx;
  } while (++calls < 40 && r.stop_reason != StopReason::kConverged);
  std::printf("slid from 160 to %.6f deg in %d calls, largest change %.3f deg\n", pose[0].y(),
              calls, largest);
  EXPECT_EQ(r.stop_reason, StopReason::kConverged);
  EXPECT_NEAR(pose[0].y(), -160.0, 1e-4);
  EXPECT_EQ(calls, 32);  // 320° at 10° per call
  EXPECT_LE(largest, 10.0 + 1e-9);

  // A target beyond the bone's length: no pose reaches it, so there is nothing to search for
  // (a search would cost every restart's iterations in every frame of the drag).
  IkProblem far = problem;
  far.handles[0].target *= 3;
  const IkResult beyond = SolveFast(hinge, far, {Vec3(0, 160, 0)}, drag);
  std::printf("beyond reach: %d iterations, %s\n", beyond.iterations,
              std::string(StopReasonName(beyond.stop_reason)).c_str());
  EXPECT_NE(beyond.stop_reason, StopReason::kConverged);
  EXPECT_LE(beyond.iterations, 10);

  drag.reach_search_restarts = 0;
  const IkResult held = SolveFast(hinge, problem, {Vec3(0, 160, 0)}, drag);
  EXPECT_EQ(held.stop_reason, StopReason::kLimit);
  EXPECT_NEAR(held.xzx[0].y(), 170.0, 1e-9);
}

TEST(FastSolver, ExtremeTargetsGiveFiniteAnglesAndNaNIsRejected) {
  const rig::Skeleton arm = testing::MakeChain(3, 1.0);
  const double inf = std::numeric_limits<double>::infinity();
  for (const Vec3& target : {Vec3(inf, 0, 0), Vec3(-inf, inf, 0), Vec3(1e300, -1e300, 1e300),
                             Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(3, 0, 0)}) {
    IkProblem problem;
    problem.handles = {{2, target, 1.0}};
    ASSERT_TRUE(ValidateIkProblem(arm, problem).ok());
    const IkResult r = SolveFast(arm, problem, std::vector<Vec3>(3, Vec3::Zero()));
    ExpectWithinLimits(arm, r.xzx);
    EXPECT_TRUE(std::isfinite(r.energy)) << target.transpose();
  }
  IkProblem nan_problem;
  nan_problem.handles = {{2, Vec3(0, std::numeric_limits<double>::quiet_NaN(), 0), 1.0}};
  const Status status = ValidateIkProblem(arm, nan_problem);
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().message, "handle 0 (bone_2): target is NaN");
}

TEST(FastSolver, IsDeterministic) {
  const rig::Skeleton arm = testing::MakeChain(5, 0.7);
  IkProblem problem;
  problem.handles = {{4, Vec3(1.2, 1.9, -0.4), 1.0}, {2, Vec3(0.9, 0.8, 0.3), 0.5}};
  const std::vector<Vec3> start(5, Vec3(3, 4, 5));
  const IkResult a = SolveFast(arm, problem, start);
  const IkResult b = SolveFast(arm, problem, start);
  ASSERT_EQ(a.xzx.size(), b.xzx.size());
  EXPECT_EQ(std::memcmp(a.xzx.data(), b.xzx.data(), a.xzx.size() * sizeof(Vec3)), 0);
  EXPECT_EQ(a.iterations, b.iterations);
}

TEST(FastSolver, BudgetStopsEarly) {
  const rig::Skeleton arm = testing::MakeChain(6, 0.5);
  IkProblem problem;
  problem.handles = {{5, Vec3(0.5, 2.5, 0.7), 1.0}};
  FastSolverOptions options;
  options.max_iterations = 1;
  const IkResult r = SolveFast(arm, problem, std::vector<Vec3>(6, Vec3::Zero()), options);
  EXPECT_EQ(r.stop_reason, StopReason::kBudget);
  EXPECT_EQ(r.iterations, 1);
}

}  // namespace
}  // namespace marionette::ik
