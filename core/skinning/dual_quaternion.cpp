#include "core/skinning/dual_quaternion.h"

#include <cassert>
#include <cmath>

namespace marionette::skinning {

bool IsRigid(const Affine& t, double tolerance) {
  const Mat3 l = t.linear();
  if (!l.allFinite()) return false;
  const double orthonormality = (l.transpose() * l - Mat3::Identity()).cwiseAbs().maxCoeff();
  return orthonormality <= tolerance && std::abs(l.determinant() - 1.0) <= tolerance;
}

DualQuaternion DualQuaternion::FromRigid(const Affine& t) {
  DualQuaternion q;
  q.real = Quat(Mat3(t.linear()));
  const Vec3 translation = t.translation();
  const Quat pure(0, translation.x(), translation.y(), translation.z());
  q.dual.coeffs() = 0.5 * (pure * q.real).coeffs();
  return q;
}

DualQuaternion DualQuaternion::Normalized() const {
  const double norm = RealNorm();
  assert(norm > 0 && "a dual quaternion with a zero real part has no rigid transform");
  DualQuaternion unit;
  unit.real.coeffs() = real.coeffs() / norm;
  unit.dual.coeffs() = dual.coeffs() / norm;
  unit.dual.coeffs() -= unit.real.coeffs().dot(unit.dual.coeffs()) * unit.real.coeffs();
  return unit;
}

Affine DualQuaternion::ToAffine() const {
  Affine t = Affine::Identity();
  t.linear() = Rotation();
  t.translation() = Translation();
  return t;
}

}  // namespace marionette::skinning
