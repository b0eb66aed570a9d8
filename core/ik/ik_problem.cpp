#include "core/ik/ik_problem.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "core/kinematics/forward_kinematics.h"
#include "core/kinematics/transformed_tips.h"
#include "core/rig/ik_chain.h"

namespace marionette::ik {
namespace {

Error EntryError(const rig::Skeleton& skeleton, const std::string& entry, int bone,
                 const std::string& what) {
  std::string name = entry;
  if (bone >= 0 && bone < skeleton.size()) name += " (" + skeleton.bone(bone).name + ")";
  return Error{name + ": " + what};
}

bool BoneInRange(const rig::Skeleton& skeleton, int bone) {
  return bone >= 0 && bone < skeleton.size();
}

Vec3 PullIn(const Vec3& target, const Vec3& centre, double far) {
  Vec3 out;
  for (int k = 0; k < 3; ++k) out[k] = std::clamp(target[k], centre[k] - far, centre[k] + far);
  return out;
}

// Bounds from the skeleton's limits; mobility 1 − stiffness (clamped to [0, 1]), 0 when locked.
void LimitsAndMobility(const rig::Skeleton& skeleton, IkSetup* setup) {
  const int n = skeleton.size();
  setup->lower.resize(3 * n);
  setup->upper.resize(3 * n);
  setup->mobility.resize(3 * n);
  for (int i = 0; i < n; ++i) {
    const rig::Bone& bone = skeleton.bone(i);
    setup->lower.segment<3>(3 * i) = bone.xzx_min;
    setup->upper.segment<3>(3 * i) = bone.xzx_max;
    for (int c = 0; c < 3; ++c) {
      const double stiffness = std::isfinite(bone.stiffness[c]) ? bone.stiffness[c] : 0.0;
      setup->mobility[3 * i + c] = 1.0 - std::clamp(stiffness, 0.0, 1.0);
    }
  }
}

// Bone b keeps its (clamped) start angles.
void Hold(int b, const Eigen::VectorXd& clamped, IkSetup* setup) {
  setup->lower.segment<3>(3 * b) = setup->upper.segment<3>(3 * b) = clamped.segment<3>(3 * b);
  setup->mobility.segment<3>(3 * b).setZero();
}

// Marks `bone` and at most `chain` ancestors (0: all of them) in *moves.
void MarkChain(const rig::Skeleton& skeleton, int bone, int chain, std::vector<bool>* moves) {
  for (int b : rig::ChainBones(skeleton, bone, chain)) (*moves)[static_cast<size_t>(b)] = true;
}

bool AnyAncestorOrSelfMarked(const rig::Skeleton& skeleton, const std::vector<bool>& marked,
                             int bone) {
  for (int b = bone; b >= 0; b = skeleton.bone(b).parent) {
    if (marked[static_cast<size_t>(b)]) return true;
  }
  return false;
}

// The bones the solve may move: the handles' chains, then the chain of every pin below a moving
// bone, repeated until no pin is added (a pin's chain can reach above another pin).
std::vector<bool> MovingBones(const rig::Skeleton& skeleton, const IkProblem& problem) {
  std::vector<bool> moves(static_cast<size_t>(skeleton.size()), false);
  for (const IkHandle& handle : problem.handles) {
    MarkChain(skeleton, handle.bone, handle.chain, &moves);
  }
  std::vector<bool> added(problem.pins.size(), false);
  for (bool grew = true; grew;) {
    grew = false;
    for (size_t p = 0; p < problem.pins.size(); ++p) {
      if (added[p] || !AnyAncestorOrSelfMarked(skeleton, moves, problem.pins[p].bone)) continue;
      MarkChain(skeleton, problem.pins[p].bone, problem.pins[p].chain, &moves);
      added[p] = grew = true;
    }
  }
  return moves;
}

// Whether some channel at or above `bone` can move (a pin there needs holding).
bool AnyAncestorMoves(const rig::Skeleton& skeleton, const std::vector<bool>& moves,
                      const IkSetup& setup, int bone) {
  for (int b = bone; b >= 0; b = skeleton.bone(b).parent) {
    if (!moves[static_cast<size_t>(b)]) continue;
    for (int c = 0; c < 3; ++c) {
      if (setup.lower[3 * b + c] < setup.upper[3 * b + c]) return true;
    }
  }
  return false;
}

// An optional pose: empty, or #bones finite angles.
Status CheckPose(const rig::Skeleton& skeleton, const std::string& name,
                 const std::vector<Vec3>& pose) {
  if (pose.empty()) return Status::Ok();
  if (pose.size() != static_cast<size_t>(skeleton.size())) {
    return Error{name + ": " + std::to_string(pose.size()) + " bones, the skeleton has " +
                 std::to_string(skeleton.size())};
  }
  for (size_t b = 0; b < pose.size(); ++b) {
    if (!pose[b].allFinite()) {
      return EntryError(skeleton, name, static_cast<int>(b), "angle is not finite");
    }
  }
  return Status::Ok();
}

}  // namespace

Status ValidateIkProblem(const rig::Skeleton& skeleton, const IkProblem& problem) {
  for (size_t h = 0; h < problem.handles.size(); ++h) {
    const IkHandle& handle = problem.handles[h];
    const std::string entry = "handle " + std::to_string(h);
    if (!BoneInRange(skeleton, handle.bone)) {
      return EntryError(skeleton, entry, -1,
                        "bone " + std::to_string(handle.bone) + " out of range");
    }
    if (handle.target.array().isNaN().any()) {
      return EntryError(skeleton, entry, handle.bone, "target is NaN");
    }
    if (!std::isfinite(handle.weight) || handle.weight < 0) {
      return EntryError(skeleton, entry, handle.bone, "weight must be a finite number ≥ 0");
    }
  }
  for (size_t p = 0; p < problem.pins.size(); ++p) {
    if (!BoneInRange(skeleton, problem.pins[p].bone)) {
      return EntryError(skeleton, "pin " + std::to_string(p), -1,
                        "bone " + std::to_string(problem.pins[p].bone) + " out of range");
    }
  }
  for (size_t h = 0; h < problem.handles.size(); ++h) {
    if (problem.handles[h].chain < 0) {
      return EntryError(skeleton, "handle " + std::to_string(h), problem.handles[h].bone,
                        "chain length must be ≥ 0");
    }
  }
  for (size_t p = 0; p < problem.pins.size(); ++p) {
    if (problem.pins[p].chain < 0) {
      return EntryError(skeleton, "pin " + std::to_string(p), problem.pins[p].bone,
                        "chain length must be ≥ 0");
    }
  }
  for (const auto& [name, pose] : {std::pair{"reference pose", &problem.reference},
                                   std::pair{"pin pose", &problem.pin_pose}}) {
    const Status status = CheckPose(skeleton, name, *pose);
    if (!status.ok()) return status;
  }
  for (size_t l = 0; l < problem.locked_bones.size(); ++l) {
    if (!BoneInRange(skeleton, problem.locked_bones[l])) {
      return EntryError(skeleton, "locked bone " + std::to_string(l), -1,
                        "bone " + std::to_string(problem.locked_bones[l]) + " out of range");
    }
  }
  return Status::Ok();
}

IkSetup ResolveIkProblem(const rig::Skeleton& skeleton, const IkProblem& problem,
                         const std::vector<Vec3>& start) {
  IkSetup setup;
  LimitsAndMobility(skeleton, &setup);
  const Eigen::VectorXd clamped = FlattenAngles(start).cwiseMax(setup.lower).cwiseMin(setup.upper);
  const std::vector<bool> moves = MovingBones(skeleton, problem);
  for (int b = 0; b < skeleton.size(); ++b) {
    if (!moves[static_cast<size_t>(b)]) Hold(b, clamped, &setup);
  }
  for (int b : problem.locked_bones) Hold(b, clamped, &setup);
  const Eigen::VectorXd reference =
      problem.reference.empty() ? clamped : FlattenAngles(problem.reference);
  setup.reference = reference.cwiseMax(setup.lower).cwiseMin(setup.upper);

  const Eigen::VectorXd held =
      problem.pin_pose.empty()
          ? clamped
          : FlattenAngles(problem.pin_pose).cwiseMax(setup.lower).cwiseMin(setup.upper);
  AffineList transforms;
  kinematics::ForwardKinematics(skeleton, kinematics::PoseFromEulerAngles(UnflattenAngles(held)),
                                &transforms);
  const std::vector<Vec3> tips = kinematics::TransformedTips(skeleton, transforms);
  const Vec3 centre = tips.empty() ? Vec3::Zero() : tips.front();
  const double far = kFarInRigSizes * skeleton.RestSize();
  for (const IkHandle& handle : problem.handles) {
    setup.bones.push_back(handle.bone);
    setup.targets.push_back(PullIn(handle.target, centre, far));
    setup.weights.push_back(handle.weight);
  }
  for (const IkPin& pin : problem.pins) {
    if (!AnyAncestorMoves(skeleton, moves, setup, pin.bone)) continue;
    setup.bones.push_back(pin.bone);
    setup.targets.push_back(tips[static_cast<size_t>(pin.bone)]);
    setup.weights.push_back(1.0);
    if (pin.orientation) {
      setup.oriented.push_back(pin.bone);
      setup.rotations.push_back(transforms[static_cast<size_t>(pin.bone)].linear());
    }
  }
  return setup;
}

Eigen::VectorXd FlattenAngles(const std::vector<Vec3>& xzx) {
  Eigen::VectorXd theta(3 * static_cast<Eigen::Index>(xzx.size()));
  for (size_t i = 0; i < xzx.size(); ++i)
    theta.segment<3>(3 * static_cast<Eigen::Index>(i)) = xzx[i];
  return theta;
}

std::vector<Vec3> UnflattenAngles(const Eigen::VectorXd& theta) {
  std::vector<Vec3> xzx(static_cast<size_t>(theta.size() / 3));
  for (size_t i = 0; i < xzx.size(); ++i)
    xzx[i] = theta.segment<3>(3 * static_cast<Eigen::Index>(i));
  return xzx;
}

}  // namespace marionette::ik
