#include "core/kinematics/forward_kinematics.h"

#include <cassert>

namespace marionette::kinematics {
namespace {

// a · b for affine 4x4 matrices (last row 0 0 0 1), column by column on 4-vectors: b's last row
// makes column j = Σ_{k<3} a.col(k) b(k, j), plus a.col(3) for the translation column. That is
// 12 vector FMAs instead of a general 4x4 product's 16, and the last row stays exactly 0 0 0 1.
// Forced inline: GCC otherwise keeps it out of line and returns the product through memory,
// which made forward kinematics 1.6x slower (bench/forward_kinematics_bench.cpp).
EIGEN_ALWAYS_INLINE Eigen::Matrix4d AffineProduct(const Eigen::Matrix4d& a,
                                                  const Eigen::Matrix4d& b) {
  Eigen::Matrix4d product;
  for (int j = 0; j < 4; ++j) {
    product.col(j) = a.col(0) * b(0, j) + a.col(1) * b(1, j) + a.col(2) * b(2, j);
  }
  product.col(3) += a.col(3);
  return product;
}

// a · [r 0; 0 1] for a 3x3 r (a rotation, or one times a scale): 9 vector FMAs; the translation
// column is a's.
EIGEN_ALWAYS_INLINE Eigen::Matrix4d TimesRotation(const Eigen::Matrix4d& a, const Mat3& r) {
  Eigen::Matrix4d product;
  for (int j = 0; j < 3; ++j) {
    product.col(j) = a.col(0) * r(0, j) + a.col(1) * r(1, j) + a.col(2) * r(2, j);
  }
  product.col(3) = a.col(3);
  return product;
}

}  // namespace

void ForwardKinematics(const rig::Skeleton& skeleton, const Pose& pose, AffineList* transforms) {
  assert(pose.size() == skeleton.size() && "one rotation per bone");
  assert((pose.translations.empty() || static_cast<int>(pose.translations.size()) == pose.size()) &&
         (pose.scales.empty() || static_cast<int>(pose.scales.size()) == pose.size()) &&
         "translations and scales: one per bone or none");
  const int n = skeleton.size();
  transforms->resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const rig::Bone& bone = skeleton.bone(i);
    // rest_T_i · [R_i K_i | d_i] · rest_T_i⁻¹ (rest space -> rest space, rotating about the
    // bone's tail, moved by d_i).
    Eigen::Matrix4d moved =
        pose.scales.empty()
            ? TimesRotation(bone.rest_T.matrix(), pose.rotations[static_cast<size_t>(i)])
            : TimesRotation(bone.rest_T.matrix(), LocalLinear(pose, bone.scale_axes, i));
    if (!pose.translations.empty()) {
      moved.col(3).head<3>() += bone.rest_T.linear() * pose.translations[static_cast<size_t>(i)];
    }
    const Eigen::Matrix4d local = AffineProduct(moved, skeleton.rest_inverse(i).matrix());
    Affine& t = (*transforms)[static_cast<size_t>(i)];
    if (bone.parent >= 0) {
      t.matrix() = AffineProduct((*transforms)[static_cast<size_t>(bone.parent)].matrix(), local);
    } else {
      t.matrix() = local;
      t.translation() += pose.root_translation;
    }
  }
}

AffineList PosedTransforms(const rig::Skeleton& skeleton, std::span<const Vec3> xzx_degrees,
                           const Vec3& root_translation) {
  Pose pose = PoseFromEulerAngles(xzx_degrees);
  pose.root_translation = root_translation;
  AffineList transforms;
  ForwardKinematics(skeleton, pose, &transforms);
  return transforms;
}

}  // namespace marionette::kinematics
