// DualQuaternion: a rigid transform q = r + ε d as a unit dual quaternion (Kavan et al. 2007,
// "Skinning with Dual Quaternions"). The real part r is the rotation's unit quaternion, the dual
// part d = ½ t r with t = (0, translation) a pure quaternion, so that q maps a point p to
// R(r) p + t. Blends Σ w_i q_i are DualQuaternions too (not unit until Normalized(), but they
// convert to the same transform either way).
// Both parts are Eigen quaternions, coefficients (x, y, z, w) as Eigen stores them; lengths are
// in the rig's units.
#pragma once

#include "core/base/math_types.h"

namespace marionette::skinning {

// Default tolerance of IsRigid: ‖LᵀL − I‖max and |det L − 1| of the linear part L. Transforms
// composed by forward kinematics are orthonormal to ~1e-15.
inline constexpr double kRigidTolerance = 1e-9;

// True when t's linear part L (3x3) is a rotation within `tolerance`: every entry of LᵀL − I and
// det L − 1 at most `tolerance` in magnitude (both dimensionless, so the tolerance is relative to
// scale). Scale, shear, reflection and non-finite entries are not rigid; translation is ignored.
bool IsRigid(const Affine& t, double tolerance = kRigidTolerance);

struct DualQuaternion {
  Quat real = Quat(0, 0, 0, 0);  // rotation part r
  Quat dual = Quat(0, 0, 0, 0);  // ½ (0, translation) r

  // The zero dual quaternion (the start of a weighted blend).
  static DualQuaternion Zero() { return {}; }
  // The identity transform: r = 1, d = 0.
  static DualQuaternion Identity() { return {Quat::Identity(), Quat(0, 0, 0, 0)}; }
  // The unit dual quaternion of a rigid map (rest -> posed space, say): rotation t.linear(),
  // translation t.translation(). `t` must be rigid (IsRigid); the sign of r is Eigen's choice.
  static DualQuaternion FromRigid(const Affine& t);

  // Weighted accumulation: *this += weight · q (both parts). Weights may be negative.
  void AddScaled(double weight, const DualQuaternion& q) {
    real.coeffs() += weight * q.real.coeffs();
    dual.coeffs() += weight * q.dual.coeffs();
  }
  // r · q.r, the 4D dot product of the real parts (negative: opposite hemispheres).
  double RealDot(const DualQuaternion& q) const { return real.coeffs().dot(q.real.coeffs()); }
  // |r|, the 4D norm of the real part.
  double RealNorm() const { return real.coeffs().norm(); }

  // The unit dual quaternion q / ‖q‖: both parts divided by |r|, then the dual part's component
  // along r removed so that r · d = 0 (Kavan's Algorithm 1 drops it when converting back). That
  // is the exact dual-number normalisation. Requires RealNorm() > 0.
  DualQuaternion Normalized() const;

  // The rigid transform of q / ‖q‖, for a unit q or a raw blend alike (real part nonzero): the
  // 1/|r|² of the normalisation is folded into the conversion (Kavan et al. 2007, Algorithm 1),
  // so a blend needs no Normalized() first. Rotation(): R(r / |r|), 3x3. Translation(): the
  // vector part of 2 d r* / |r|², in the rig's units. TransformPoint(p) = R p + t;
  // RotateVector(v) = R v (normals, directions); ToAffine(): both as one rigid transform.
  // Inline: DualQuaternionSkinning calls them once per vertex.
  Mat3 Rotation() const {
    const double s = 2.0 / real.squaredNorm();
    const double w = real.w(), x = real.x(), y = real.y(), z = real.z();
    Mat3 r;
    r << 1 - s * (y * y + z * z), s * (x * y - w * z), s * (x * z + w * y),  //
        s * (x * y + w * z), 1 - s * (x * x + z * z), s * (y * z - w * x),   //
        s * (x * z - w * y), s * (y * z + w * x), 1 - s * (x * x + y * y);
    return r;
  }
  Vec3 Translation() const {
    // vec(d r*) = w_r v_d − w_d v_r + v_r × v_d.
    const double s = 2.0 / real.squaredNorm();
    return s * (real.w() * dual.vec() - dual.w() * real.vec() + real.vec().cross(dual.vec()));
  }
  Vec3 TransformPoint(const Vec3& p) const { return Rotation() * p + Translation(); }
  Vec3 RotateVector(const Vec3& v) const { return Rotation() * v; }
  Affine ToAffine() const;
};

}  // namespace marionette::skinning
