#include "core/ik/straight_hinges.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include "core/base/angles.h"
#include "core/kinematics/forward_kinematics.h"
#include "core/kinematics/tip_jacobian.h"
#include "core/kinematics/world_rotation_to_angles.h"

namespace marionette::ik {
namespace {

constexpr double kAtStopDegrees = 1e-6;  // a bend this close to a limit sits on it

Vec3 Joint(const rig::Skeleton& skeleton, const AffineList& transforms, int bone) {
  return transforms[static_cast<size_t>(bone)] * skeleton.bone(bone).rest_T.translation();
}

Vec3 Tip(const rig::Skeleton& skeleton, const AffineList& transforms, int bone) {
  const rig::Bone& b = skeleton.bone(bone);
  return transforms[static_cast<size_t>(bone)] * (b.rest_T * Vec3(b.length, 0, 0));
}

// A straight hinge i and what bending it would do for one residual tip.
struct Hinge {
  int bone = -1;
  double bend = 0;  // degrees of θ2 (signed: the fold direction) that bring the reach to the target
};

// The tip's signed angle α (radians) about the bend axis n (unit, world) from the direction of
// the hinge's parent joint o_p, seen from the hinge's joint o_h: the interior angle is |α|.
double TipAngle(const Vec3& o_p, const Vec3& o_h, const Vec3& x, const Vec3& n) {
  const Vec3 u = o_p - o_h, v = x - o_h;
  return std::atan2(n.dot(u.cross(v)), u.dot(v));
}

// The θ2 change (degrees, signed like `direction`, +1 or −1) that makes the limb o_p – o_h – x
// reach |q − o_p|: α must go to ±γ with γ = acos((a² + b² − d²)/(2ab)); the shorter turn in
// `direction` to either. 0 when the target is not inside the reach.
double BendToReach(const Vec3& o_p, const Vec3& o_h, const Vec3& x, const Vec3& q, const Vec3& n,
                   double direction) {
  const double a = (o_p - o_h).norm(), b = (x - o_h).norm(), d = (q - o_p).norm();
  if (a <= 0 || b <= 0 || d >= (x - o_p).norm() * (1 - 1e-9)) return 0;
  const double gamma = std::acos(std::clamp((a * a + b * b - d * d) / (2 * a * b), -1.0, 1.0));
  const double alpha = TipAngle(o_p, o_h, x, n);
  double best = -1;
  for (const double goal : {gamma, -gamma}) {
    double change = std::fmod(direction * (goal - alpha), 2 * std::numbers::pi);
    if (change < 0) change += 2 * std::numbers::pi;
    if (best < 0 || change < best) best = change;
  }
  return direction * best * kDegreesPerRadian;
}

// The direction a hinge folds: the sign of its preferred bend (from straight); else, for a bend
// that stops at straight (θ2 ∈ [0, max] or [min, 0], an elbow's or a knee's), into its range;
// else none (0): a bend free both ways, or stopped elsewhere, folds by the gradient.
double FoldDirection(const rig::Bone& bone, const IkSetup& setup, int i) {
  if (bone.preferred_xzx && bone.preferred_xzx->y() != 0) {
    return bone.preferred_xzx->y() > 0 ? 1.0 : -1.0;
  }
  if (std::abs(setup.lower[3 * i + 1]) <= kAtStopDegrees) return 1.0;
  if (std::abs(setup.upper[3 * i + 1]) <= kAtStopDegrees) return -1.0;
  return 0;
}

// Among `bone` and its ancestors that have a parent, the hinge to fold for `target`: one whose
// bend can move, that has a fold direction, and that folding would first straighten (its tip is
// on the near side: the interior angle grows as it bends, so the gradient holds it back), when
// the target is inside the reach. Of those, the one whose fold moves the tip least (a knee before
// the ankle below it, whose short lever needs a large turn); none when no hinge needs it.
Hinge StraightHinge(const rig::Skeleton& skeleton, const IkSetup& setup,
                    const Eigen::VectorXd& theta, const AffineList& transforms, int bone,
                    const Vec3& target) {
  const std::vector<Vec3> xzx = UnflattenAngles(theta);
  const Vec3 tip = Tip(skeleton, transforms, bone);
  Hinge best;
  double best_motion = 0;
  for (int i = bone; i >= 0 && skeleton.bone(i).parent >= 0; i = skeleton.bone(i).parent) {
    const double direction = FoldDirection(skeleton.bone(i), setup, i);
    if (direction == 0 || !(setup.lower[3 * i + 1] < setup.upper[3 * i + 1])) continue;
    Vec3 joint;
    const Vec3 axis = kinematics::ChannelAxes(skeleton, xzx, transforms, i, &joint).col(1);
    const Vec3 pivot = Joint(skeleton, transforms, skeleton.bone(i).parent);
    const double alpha = TipAngle(pivot, joint, tip, axis);
    const bool straight = std::abs(alpha) >= std::numbers::pi - 1e-9;   // α = ±π alike
    const bool on_stop = std::abs(theta[3 * i + 1]) <= kAtStopDegrees;  // θ2 = 0, at straight
    if (!straight && !on_stop && direction * alpha < 0) continue;       // already folding
    const double bend = BendToReach(pivot, joint, tip, target, axis, direction);
    const double motion = std::abs(bend) * (tip - joint).norm();
    if (bend != 0 && (best.bone < 0 || motion < best_motion)) {
      best = {i, bend};
      best_motion = motion;
    }
  }
  return best;
}

// θ with the hinge's parent p turned about its joint so that the tip of `bone` points at
// `target` again (the shortest turn, posed space), within [lower, upper]: with the hinge bent to
// the target's distance this is two-bone IK, and the tip lands on the target.
Eigen::VectorXd Reaimed(const rig::Skeleton& skeleton, const Eigen::VectorXd& lower,
                        const Eigen::VectorXd& upper, Eigen::VectorXd theta, int p, int bone,
                        const Vec3& target) {
  const std::vector<Vec3> xzx = UnflattenAngles(theta);
  const AffineList transforms = kinematics::PosedTransforms(skeleton, xzx);
  const Vec3 pivot = Joint(skeleton, transforms, p);
  const Mat3 turn =
      Eigen::Quaterniond::FromTwoVectors(Tip(skeleton, transforms, bone) - pivot, target - pivot)
          .toRotationMatrix();
  const Vec3& now = xzx[static_cast<size_t>(p)];
  const Mat3 frame = kinematics::ChannelFrame(skeleton, xzx, transforms, p).linear();
  theta.segment<3>(3 * p) = kinematics::AnglesAfterWorldRotation(frame, now, turn, now);
  return theta.cwiseMax(lower).cwiseMin(upper);
}

// θ with the hinge bent (its bend, and its other channels by the same fraction of the way toward
// its preferred pose, if any) and its parent re-aimed at the target, within [lower, upper].
Eigen::VectorXd Bent(const rig::Skeleton& skeleton, const Eigen::VectorXd& lower,
                     const Eigen::VectorXd& upper, const Eigen::VectorXd& theta, const Hinge& hinge,
                     int bone, const Vec3& target) {
  const int i = hinge.bone;
  Eigen::VectorXd c = theta;
  const std::optional<Vec3>& preferred = skeleton.bone(i).preferred_xzx;
  const Vec3 now = theta.segment<3>(3 * i);
  if (preferred && preferred->y() != now.y()) {
    const double t = std::min(std::abs(hinge.bend / (preferred->y() - now.y())), 1.0);
    c.segment<3>(3 * i) = now + t * (*preferred - now);
    c[3 * i + 1] = now.y() + hinge.bend;
  } else {
    c[3 * i + 1] += hinge.bend;
  }
  c = c.cwiseMax(lower).cwiseMin(upper);
  if (c == theta) return theta;
  return Reaimed(skeleton, lower, upper, c, skeleton.bone(i).parent, bone, target);
}

}  // namespace

HingeFolds FoldStraightHinges(const rig::Skeleton& skeleton, const IkSetup& setup,
                              const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                              const Eigen::VectorXd& theta, const AffineList& transforms) {
  HingeFolds folds{theta, {}};
  std::vector<bool> done(static_cast<size_t>(skeleton.size()), false);
  for (size_t k = 0; k < setup.bones.size(); ++k) {
    const Hinge hinge =
        StraightHinge(skeleton, setup, theta, transforms, setup.bones[k], setup.targets[k]);
    if (hinge.bone < 0 || done[static_cast<size_t>(hinge.bone)]) continue;
    done[static_cast<size_t>(hinge.bone)] = true;
    folds.theta =
        Bent(skeleton, lower, upper, folds.theta, hinge, setup.bones[k], setup.targets[k]);
    folds.held.push_back({3 * hinge.bone + 1, hinge.bend > 0 ? 1.0 : -1.0});
  }
  return folds;
}

}  // namespace marionette::ik
