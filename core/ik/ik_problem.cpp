#include "core/ik/ik_problem.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/kinematics/forward_kinematics.h"
#include "core/kinematics/transformed_tips.h"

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
    if (!BoneInRange(skeleton, problem.pins[p])) {
      return EntryError(skeleton, "pin " + std::to_string(p), -1,
                        "bone " + std::to_string(problem.pins[p]) + " out of range");
    }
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
  const int n = skeleton.size();
  IkSetup setup;
  setup.lower.resize(3 * n);
  setup.upper.resize(3 * n);
  for (int i = 0; i < n; ++i) {
    setup.lower.segment<3>(3 * i) = skeleton.bone(i).xzx_min;
    setup.upper.segment<3>(3 * i) = skeleton.bone(i).xzx_max;
  }
  const Eigen::VectorXd clamped = FlattenAngles(start).cwiseMax(setup.lower).cwiseMin(setup.upper);
  for (int b : problem.locked_bones) {
    setup.lower.segment<3>(3 * b) = setup.upper.segment<3>(3 * b) = clamped.segment<3>(3 * b);
  }
  AffineList transforms;
  kinematics::ForwardKinematics(skeleton, kinematics::PoseFromEulerAngles(UnflattenAngles(clamped)),
                                &transforms);
  const std::vector<Vec3> tips = kinematics::TransformedTips(skeleton, transforms);
  const Vec3 centre = tips.empty() ? Vec3::Zero() : tips.front();
  const double far = kFarInRigSizes * skeleton.RestSize();
  for (const IkHandle& handle : problem.handles) {
    setup.bones.push_back(handle.bone);
    setup.targets.push_back(PullIn(handle.target, centre, far));
    setup.weights.push_back(handle.weight);
  }
  for (int pin : problem.pins) {
    setup.bones.push_back(pin);
    setup.targets.push_back(tips[static_cast<size_t>(pin)]);
    setup.weights.push_back(1.0);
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
