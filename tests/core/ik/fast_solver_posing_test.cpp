// The fast solver posing the default character's skeleton as an animator would: chains that
// confine a drag, stiffness and least change that keep the body still, elbows and knees that
// fold from straight, planted feet, and drags that never jump. Each test prints its numbers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "core/character/default_character.h"
#include "core/character/humanoid_skeleton.h"
#include "core/ik/drag_change_cap.h"
#include "core/ik/fast_solver.h"
#include "core/kinematics/forward_kinematics.h"
#include "core/kinematics/transformed_tips.h"
#include "core/rig/ik_chain.h"

namespace marionette::ik {
namespace {

struct Humanoid {
  rig::Skeleton skeleton = character::HumanoidSkeleton();
  int Bone(const char* name) const { return skeleton.FindBone(name); }
  double size = skeleton.RestSize();
  std::vector<Vec3> rest = std::vector<Vec3>(static_cast<size_t>(skeleton.size()), Vec3::Zero());
};

AffineList Transforms(const rig::Skeleton& s, const std::vector<Vec3>& xzx) {
  return kinematics::PosedTransforms(s, xzx);
}

std::vector<Vec3> Tips(const rig::Skeleton& s, const std::vector<Vec3>& xzx) {
  return kinematics::TransformedTips(s, Transforms(s, xzx));
}

bool IsDescendantOrSelf(const rig::Skeleton& s, int bone, int ancestor) {
  for (int b = bone; b >= 0; b = s.bone(b).parent) {
    if (b == ancestor) return true;
  }
  return false;
}

// The rest pose with the left arm's upper arm, forearm and hand at random in-limit angles.
std::vector<Vec3> RandomArmPose(const Humanoid& h, std::mt19937* rng) {
  std::vector<Vec3> xzx = h.rest;
  for (const char* name : {"upper_arm.L", "forearm.L", "hand.L"}) {
    const rig::Bone& bone = h.skeleton.bone(h.Bone(name));
    for (int c = 0; c < 3; ++c) {
      xzx[static_cast<size_t>(h.Bone(name))][c] =
          std::uniform_real_distribution<double>(bone.xzx_min[c], bone.xzx_max[c])(*rng);
    }
  }
  return xzx;
}

// hand.L pulled to `target` with both feet planted (chain 2, as the default character's).
IkProblem HandProblem(const Humanoid& h, const Vec3& target, int chain) {
  IkProblem problem;
  problem.handles = {{h.Bone("hand.L"), target, 1.0, chain}};
  problem.pins = {{h.Bone("foot.L"), true, character::kFootChain},
                  {h.Bone("foot.R"), true, character::kFootChain}};
  return problem;
}

// The furthest any tip outside the left arm (upper arm and everything below it) moved.
double BodyMotion(const Humanoid& h, const std::vector<Vec3>& before,
                  const std::vector<Vec3>& after) {
  const std::vector<Vec3> a = Tips(h.skeleton, before), b = Tips(h.skeleton, after);
  double worst = 0;
  for (int i = 0; i < h.skeleton.size(); ++i) {
    if (IsDescendantOrSelf(h.skeleton, i, h.Bone("upper_arm.L"))) continue;
    worst = std::max(worst, (a[static_cast<size_t>(i)] - b[static_cast<size_t>(i)]).norm());
  }
  return worst;
}

double Median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

TEST(FastSolverPosing, AReachableTargetMovesOnlyTheChain) {
  const Humanoid h;
  std::mt19937 rng(11);
  const std::vector<int> chain = rig::ChainBones(h.skeleton, h.Bone("hand.L"), 3);
  double worst_outside = 0;
  int reached = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 target = Tips(h.skeleton, RandomArmPose(h, &rng))[h.Bone("hand.L")];
    const IkResult r = SolveFast(h.skeleton, HandProblem(h, target, 3), h.rest);
    reached += r.stop_reason == StopReason::kConverged;
    const AffineList before = Transforms(h.skeleton, h.rest), after = Transforms(h.skeleton, r.xzx);
    for (int i = 0; i < h.skeleton.size(); ++i) {
      bool moved_by_chain = false;
      for (int c : chain) moved_by_chain = moved_by_chain || IsDescendantOrSelf(h.skeleton, i, c);
      if (moved_by_chain) continue;
      const size_t k = static_cast<size_t>(i);
      worst_outside = std::max(worst_outside, (after[k].matrix() - before[k].matrix()).norm());
      EXPECT_EQ(r.xzx[k], h.rest[k]) << h.skeleton.bone(i).name;
    }
  }
  std::printf("chain of 3: %d of 200 reached; bones outside the chain moved %.3g (x rig size)\n",
              reached, worst_outside / h.size);
  EXPECT_EQ(reached, 200);
  EXPECT_LE(worst_outside, 1e-9 * h.size);
}

TEST(FastSolverPosing, WithAChainToTheRootTheBodyBarelyMovesForWhatTheArmCanReach) {
  const Humanoid h;
  std::mt19937 rng(5);
  std::vector<double> motion;
  int reached = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const Vec3 target = Tips(h.skeleton, RandomArmPose(h, &rng))[h.Bone("hand.L")];
    const IkResult r = SolveFast(h.skeleton, HandProblem(h, target, 0), h.rest);
    reached += r.stop_reason == StopReason::kConverged;
    motion.push_back(BodyMotion(h, h.rest, r.xzx) / h.size);
  }
  const double median = Median(motion), worst = *std::max_element(motion.begin(), motion.end());
  std::printf("chain 0: %d of 1000 reached; body moved median %.4f, worst %.4f (x rig size)\n",
              reached, median, worst);
  EXPECT_GE(reached, 990);
  EXPECT_LE(median, 0.02);
}

TEST(FastSolverPosing, AStraightElbowFoldsTheWayItPrefersOnTheFirstFrame) {
  Humanoid h;
  const int hand = h.Bone("hand.L"), forearm = h.Bone("forearm.L");
  const std::vector<Vec3> rest_tips = Tips(h.skeleton, h.rest);
  const Vec3 shoulder =
      h.skeleton.bone(h.Bone("upper_arm.L")).rest_T.translation();  // rest space = posed at rest
  // Straight toward the shoulder, to 70% of the reach: no first-order way to fold.
  const Vec3 target = shoulder + 0.7 * (rest_tips[static_cast<size_t>(hand)] - shoulder);
  ASSERT_EQ(h.rest[static_cast<size_t>(forearm)].y(), h.skeleton.bone(forearm).xzx_min.y());
  FastSolverOptions drag;
  drag.max_restarts = 0;
  drag.max_change_degrees = kDragChangeDegrees;
  const IkResult first = SolveFast(h.skeleton, HandProblem(h, target, 3), h.rest, drag);
  std::vector<Vec3> pose = first.xzx;
  IkResult last = first;
  for (int frame = 1; frame < 30 && last.stop_reason != StopReason::kConverged; ++frame) {
    last = SolveFast(h.skeleton, HandProblem(h, target, 3), pose, drag);
    pose = last.xzx;
  }
  const Vec3& elbow = pose[static_cast<size_t>(forearm)];
  std::printf("first frame: elbow bend %.2f deg; after the drag: bend %.2f, twist %.2f deg, %s\n",
              first.xzx[static_cast<size_t>(forearm)].y(), elbow.y(), elbow.z(),
              std::string(StopReasonName(last.stop_reason)).c_str());
  EXPECT_GE(first.xzx[static_cast<size_t>(forearm)].y(), 5.0);
  EXPECT_EQ(last.stop_reason, StopReason::kConverged);
  EXPECT_GE(elbow.y(), 40.0);
  EXPECT_LE(std::abs(elbow.z()), 10.0);  // toward the preferred (0, 90, 0): the forearm folds
                                         // in the bend plane, not twisted out of it
}

TEST(FastSolverPosing, AStraightHingeWithoutAPreferenceStillFolds) {
  Humanoid h;
  std::vector<rig::Bone> bones(h.skeleton.bones().begin(), h.skeleton.bones().end());
  for (rig::Bone& b : bones) b.preferred_xzx.reset();
  h.skeleton = rig::Skeleton::Create(std::move(bones), "humanoid").value();
  const int foot = h.Bone("foot.L"), shin = h.Bone("shin.L");
  const Vec3 hip = h.skeleton.bone(h.Bone("thigh.L")).rest_T.translation();
  const Vec3 rest_tip = Tips(h.skeleton, h.rest)[static_cast<size_t>(foot)];
  IkProblem problem;
  problem.handles = {{foot, hip + 0.6 * (rest_tip - hip), 1.0, character::kFootChain}};
  FastSolverOptions drag;
  drag.max_restarts = 0;
  const IkResult r = SolveFast(h.skeleton, problem, h.rest, drag);
  std::printf("knee without preference: bend %.2f deg, %s, residual %.3g\n",
              r.xzx[static_cast<size_t>(shin)].y(),
              std::string(StopReasonName(r.stop_reason)).c_str(), r.residual);
  EXPECT_EQ(r.stop_reason, StopReason::kConverged);
  EXPECT_GE(r.xzx[static_cast<size_t>(shin)].y(), 40.0);
}

TEST(FastSolverPosing, PlantedFeetKeepTheirToesWhileTheBodyLeans) {
  const Humanoid h;
  const int hand = h.Bone("hand.L");
  // Knees a little bent, as a character stands ready to move (straight knees on their stops
  // cannot follow the hips without lifting the feet).
  std::vector<Vec3> start = h.rest;
  for (const char* side : {"L", "R"}) {
    start[static_cast<size_t>(h.Bone((std::string("thigh.") + side).c_str()))] = Vec3(0, 15, 0);
    start[static_cast<size_t>(h.Bone((std::string("shin.") + side).c_str()))] = Vec3(0, 30, 0);
    start[static_cast<size_t>(h.Bone((std::string("foot.") + side).c_str()))] = Vec3(0, -15, 0);
  }
  // In front and low, with the spine and the clavicle locked: the hips must turn to reach.
  const std::vector<Vec3> rest_tips = Tips(h.skeleton, start);
  const Vec3 target = rest_tips[static_cast<size_t>(hand)] + Vec3(0.05, -0.15, 0.35);
  for (const bool planted : {true, false}) {
    IkProblem problem = HandProblem(h, target, 0);
    for (IkPin& pin : problem.pins) pin.orientation = planted;
    for (const char* name : {"spine.001", "spine.002", "spine.003", "clavicle.L"}) {
      problem.locked_bones.push_back(h.Bone(name));
    }
    const IkResult r = SolveFast(h.skeleton, problem, start);
    const std::vector<Vec3> tips = Tips(h.skeleton, r.xzx);
    double feet = 0, toes = 0;
    for (const char* side : {"L", "R"}) {
      const size_t f = static_cast<size_t>(h.Bone((std::string("foot.") + side).c_str()));
      const size_t t = static_cast<size_t>(h.Bone((std::string("toe.") + side).c_str()));
      feet = std::max(feet, (tips[f] - rest_tips[f]).norm());
      toes = std::max(toes, (tips[t] - rest_tips[t]).norm());
    }
    const double hips = (tips[static_cast<size_t>(h.Bone("hips"))] - rest_tips[0]).norm();
    std::printf(
        "%s pins: hips moved %.3f m, feet %.3g, toes %.3g (x rig size); %s, residual %.3g\n",
        planted ? "planted" : "position-only", hips, feet / h.size, toes / h.size,
        std::string(StopReasonName(r.stop_reason)).c_str(), r.residual);
    EXPECT_GE(hips, 0.02);  // the body did lean
    EXPECT_LE(feet, 1e-6 * h.size);
    if (planted) {
      EXPECT_LE(toes, 1e-6 * h.size);
    } else {
      EXPECT_GE(toes, 1e-4 * h.size);  // a position-only pin lets the foot turn about its tip
    }
  }
}

TEST(FastSolverPosing, ADragNeverJumpsWhileTheTargetMovesALittle) {
  const Humanoid h;
  std::mt19937 rng(3);
  FastSolverOptions drag;
  drag.max_restarts = 0;
  drag.max_change_degrees = kDragChangeDegrees;
  // No wall-time budget (the editor gives 2 ms): on a loaded machine a budget would cut solves
  // short at random, and what is checked here is the cap, frame by frame.
  drag.max_microseconds = 0;
  std::vector<Vec3> pose = h.rest;
  Vec3 target = Tips(h.skeleton, h.rest)[static_cast<size_t>(h.Bone("hand.L"))];
  double largest = 0;
  int frames = 0, converged = 0;
  for (int leg = 0; leg < 10; ++leg) {
    const Vec3 goal = Tips(h.skeleton, RandomArmPose(h, &rng))[h.Bone("hand.L")];
    const Vec3 step = (goal - target) / std::ceil((goal - target).norm() / (0.01 * h.size));
    while ((goal - target).norm() > 1e-9) {
      target += step.norm() < (goal - target).norm() ? step : Vec3(goal - target);
      IkProblem problem = HandProblem(h, target, 3);
      problem.pin_pose = h.rest;
      const IkResult r = SolveFast(h.skeleton, problem, pose, drag);
      for (size_t b = 0; b < pose.size(); ++b) {
        largest = std::max(largest, (r.xzx[b] - pose[b]).cwiseAbs().maxCoeff());
      }
      pose = r.xzx;
      ++frames;
      converged += r.stop_reason == StopReason::kConverged;
    }
  }
  std::printf(
      "%d drag frames, target moving <= 1%% of the rig size each: largest change %.3f deg, %d "
      "converged\n",
      frames, largest, converged);
  EXPECT_LE(largest, 10.0 + 1e-9);
  EXPECT_GE(converged, 0.95 * frames);  // the cap seldom holds a frame back
}

}  // namespace
}  // namespace marionette::ik
