#include "core/ik/held_rotations.h"

#include <algorithm>
#include <numbers>

#include "core/base/angles.h"
#include "core/kinematics/tip_jacobian.h"

namespace marionette::ik {
namespace {}  // namespace

double HeldRotationLever(const rig::Skeleton& skeleton, int bone) {
  return std::max(skeleton.bone(bone).length, 0.1 * skeleton.RestSize());
}

Eigen::VectorXd HeldRotationResiduals(const rig::Skeleton& skeleton, const IkSetup& setup,
                                      const AffineList& transforms) {
  Eigen::VectorXd r(3 * static_cast<Eigen::Index>(setup.oriented.size()));
  for (size_t k = 0; k < setup.oriented.size(); ++k) {
    const int bone = setup.oriented[k];
    const Mat3 error =
        transforms[static_cast<size_t>(bone)].linear() * setup.rotations[k].transpose();
    const Eigen::AngleAxisd angle_axis(error);
    r.segment<3>(3 * static_cast<Eigen::Index>(k)) =
        HeldRotationLever(skeleton, bone) * angle_axis.angle() * angle_axis.axis();
  }
  return r;
}

Eigen::MatrixXd HeldRotationJacobian(const rig::Skeleton& skeleton, const IkSetup& setup,
                                     std::span<const Vec3> xzx_degrees,
                                     const AffineList& transforms) {
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(3 * static_cast<Eigen::Index>(setup.oriented.size()),
                                            3 * static_cast<Eigen::Index>(skeleton.size()));
  for (size_t k = 0; k < setup.oriented.size(); ++k) {
    const double lever = HeldRotationLever(skeleton, setup.oriented[k]);
    for (int b = setup.oriented[k]; b >= 0; b = skeleton.bone(b).parent) {
      Vec3 joint;
      const Mat3 axes = kinematics::ChannelAxes(skeleton, xzx_degrees, transforms, b, &joint);
      j.block<3, 3>(3 * static_cast<Eigen::Index>(k), 3 * b) = (lever * kRadiansPerDegree) * axes;
    }
  }
  return j;
}

}  // namespace marionette::ik
