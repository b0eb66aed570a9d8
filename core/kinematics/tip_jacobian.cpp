#include "core/kinematics/tip_jacobian.h"

#include <cassert>
#include <cmath>
#include <numbers>

#include "core/base/angles.h"
#include "core/kinematics/euler_angles_to_transform.h"

namespace marionette::kinematics {
namespace {}  // namespace

Affine ChannelFrame(const rig::Skeleton& skeleton, std::span<const Vec3> xzx_degrees,
                    const AffineList& transforms, int bone) {
  Affine rotation = Affine::Identity();
  rotation.linear() = EulerAnglesToRotation(xzx_degrees[static_cast<size_t>(bone)]).transpose();
  return transforms[static_cast<size_t>(bone)] * skeleton.bone(bone).rest_T * rotation;
}

Mat3 ChannelAxes(const rig::Skeleton& skeleton, std::span<const Vec3> xzx_degrees,
                 const AffineList& transforms, int bone, Vec3* joint) {
  // In the bone's posed frame G = T · rest_T = F · R (no trigonometry needed for G):
  //   θ1 axis = G e_x;  θ2 axis = F Rx(θ3) e_z = G Rx(−θ1) e_z = G (0, sin θ1, cos θ1);
  //   θ3 axis = F e_x = G Rx(−θ1) Rz(−θ2) e_x = G (cos θ2, −sin θ2 cos θ1, sin θ2 sin θ1).
  const Vec3& xzx = xzx_degrees[static_cast<size_t>(bone)];
  const Affine g = transforms[static_cast<size_t>(bone)] * skeleton.bone(bone).rest_T;
  const double t1 = xzx.x() * kRadiansPerDegree, t2 = xzx.y() * kRadiansPerDegree;
  const double c1 = std::cos(t1), s1 = std::sin(t1), c2 = std::cos(t2), s2 = std::sin(t2);
  *joint = g.translation();
  Mat3 axes;
  axes.col(0) = g.linear().col(0);
  axes.col(1) = g.linear() * Vec3(0, s1, c1);
  axes.col(2) = g.linear() * Vec3(c2, -s2 * c1, s2 * s1);
  return axes;
}

void TipJacobian(const rig::Skeleton& skeleton, std::span<const Vec3> xzx_degrees,
                 const AffineList& transforms, std::span<const int> tip_bones,
                 Eigen::MatrixXd* jacobian) {
  const int n = skeleton.size();
  assert(static_cast<int>(xzx_degrees.size()) == n && static_cast<int>(transforms.size()) == n);
  jacobian->setZero(3 * static_cast<Eigen::Index>(tip_bones.size()), 3 * n);
  std::vector<Vec3> tips(tip_bones.size());
  for (size_t k = 0; k < tip_bones.size(); ++k) {
    const rig::Bone& b = skeleton.bone(tip_bones[k]);
    tips[k] = transforms[static_cast<size_t>(tip_bones[k])] * (b.rest_T * Vec3(b.length, 0, 0));
  }
  // moves[k * n + i]: bone i is tip k's bone or one of its ancestors.
  std::vector<char> moves(tip_bones.size() * static_cast<size_t>(n), 0);
  std::vector<char> any(static_cast<size_t>(n), 0);
  for (size_t k = 0; k < tip_bones.size(); ++k) {
    for (int b = tip_bones[k]; b >= 0; b = skeleton.bone(b).parent) {
      moves[k * static_cast<size_t>(n) + static_cast<size_t>(b)] = 1;
      any[static_cast<size_t>(b)] = 1;
    }
  }
  for (int i = 0; i < n; ++i) {
    if (!any[static_cast<size_t>(i)]) continue;
    Vec3 joint;
    const Mat3 axes = ChannelAxes(skeleton, xzx_degrees, transforms, i, &joint);
    for (size_t k = 0; k < tip_bones.size(); ++k) {
      if (!moves[k * static_cast<size_t>(n) + static_cast<size_t>(i)]) continue;
      for (int c = 0; c < 3; ++c) {
        jacobian->block<3, 1>(3 * static_cast<Eigen::Index>(k), 3 * i + c) =
            kRadiansPerDegree * axes.col(c).cross(tips[k] - joint);
      }
    }
  }
}

}  // namespace marionette::kinematics
