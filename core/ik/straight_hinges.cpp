#include "core/ik/straight_hinges.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

namespace marionette::ik {
namespace {

constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;
constexpr double kAtStopDegrees = 1e-6;  // a bend this close to a limit sits on it

Vec3 Joint(const rig::Skeleton& skeleton, const AffineList& transforms, int bone) {
  return transforms[static_cast<size_t>(bone)] * skeleton.bone(bone).rest_T.translation();
}

Vec3 Tip(const rig::Skeleton& skeleton, const AffineList& transforms, int bone) {
  const rig::Bone& b = skeleton.bone(bone);
  return transforms[static_cast<size_t>(bone)] * (b.rest_T * Vec3(b.length, 0, 0));
}

// Whether bone i's bend can move and sits on one of its limits.
bool BendAtStop(const IkSetup& setup, const Eigen::VectorXd& theta, int i) {
  const Eigen::Index c = 3 * i + 1;
  if (!(setup.lower[c] < setup.upper[c])) return false;
  return std::abs(theta[c] - setup.lower[c]) <= kAtStopDegrees ||
         std::abs(theta[c] - setup.upper[c]) <= kAtStopDegrees;
}

// The bend (degrees, ≥ 0) that brings the reach of the limb o_p – o_h – x to |q − o_p|.
double BendToReach(const Vec3& o_p, const Vec3& o_h, const Vec3& x, const Vec3& q) {
  const double a = (o_h - o_p).norm(), b = (x - o_h).norm();
  const double reach = (x - o_p).norm(), d = (q - o_p).norm();
  if (a <= 0 || b <= 0 || d >= reach * (1 - 1e-9)) return 0;
  auto interior = [&](double length) {
    return std::acos(std::clamp((a * a + b * b - length * length) / (2 * a * b), -1.0, 1.0));
  };
  return std::max(0.0, interior(reach) - interior(d)) * kDegreesPerRadian;
}

// Among `bone` and its ancestors that have a parent and a movable bend sitting on a stop, the
// one whose bend toward the target moves the tip the most (bend × lever: the knee rather than the
// foot under it); -1 when none needs bending. *bend: its bend, degrees.
int StraightHinge(const rig::Skeleton& skeleton, const IkSetup& setup, const Eigen::VectorXd& theta,
                  const AffineList& transforms, int bone, const Vec3& target, double* bend) {
  const Vec3 tip = Tip(skeleton, transforms, bone);
  int best = -1;
  double best_motion = 0;
  for (int i = bone; i >= 0 && skeleton.bone(i).parent >= 0; i = skeleton.bone(i).parent) {
    if (!BendAtStop(setup, theta, i)) continue;
    const Vec3 joint = Joint(skeleton, transforms, i);
    const double b =
        BendToReach(Joint(skeleton, transforms, skeleton.bone(i).parent), joint, tip, target);
    const double motion = b * (tip - joint).norm();
    if (motion > best_motion) {
      best = i;
      best_motion = motion;
      *bend = b;
    }
  }
  return best;
}

// θ with hinge i bent by `bend` degrees: toward its preferred pose, or along θ2 the way that
// gives the lower energy.
Eigen::VectorXd Bent(const rig::Skeleton& skeleton, const Eigen::VectorXd& lower,
                     const Eigen::VectorXd& upper, const Eigen::VectorXd& theta, int i, double bend,
                     const std::function<double(const Eigen::VectorXd&)>& energy) {
  const std::optional<Vec3>& preferred = skeleton.bone(i).preferred_xzx;
  std::vector<Eigen::VectorXd> candidates;
  if (preferred) {
    const Vec3 now = theta.segment<3>(3 * i);
    const double span = std::abs(preferred->y() - now.y());
    if (span <= kAtStopDegrees) return theta;
    Eigen::VectorXd c = theta;
    c.segment<3>(3 * i) = now + std::min(bend / span, 1.0) * (*preferred - now);
    candidates.push_back(c);
  } else {
    for (double sign : {1.0, -1.0}) {
      Eigen::VectorXd c = theta;
      c[3 * i + 1] += sign * bend;
      candidates.push_back(c);
    }
  }
  Eigen::VectorXd best = theta;
  double best_energy = 0;
  bool found = false;
  for (Eigen::VectorXd& c : candidates) {
    c = c.cwiseMax(lower).cwiseMin(upper);
    if (c == theta) continue;
    const double e = energy(c);
    if (!found || e < best_energy) {
      best = c;
      best_energy = e;
      found = true;
    }
  }
  return best;
}

}  // namespace

Eigen::VectorXd BendStraightHinges(const rig::Skeleton& skeleton, const IkSetup& setup,
                                   const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                                   const Eigen::VectorXd& theta, const AffineList& transforms,
                                   const std::function<double(const Eigen::VectorXd&)>& energy) {
  Eigen::VectorXd out = theta;
  std::vector<bool> done(static_cast<size_t>(skeleton.size()), false);
  for (size_t k = 0; k < setup.bones.size(); ++k) {
    double bend = 0;
    const int hinge =
        StraightHinge(skeleton, setup, theta, transforms, setup.bones[k], setup.targets[k], &bend);
    if (hinge < 0 || done[static_cast<size_t>(hinge)]) continue;
    done[static_cast<size_t>(hinge)] = true;
    out = Bent(skeleton, lower, upper, out, hinge, bend, energy);
  }
  return out;
}

}  // namespace marionette::ik
