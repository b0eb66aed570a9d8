#include "core/kinematics/rotation_to_euler_angles.h"

#include <cmath>
#include <numbers>

#include "core/base/angles.h"
#include "core/kinematics/euler_angles_to_transform.h"

namespace marionette::kinematics {
namespace {

constexpr double kSingular = 1e-12;  // sin θ2 below this: a straight (or fully folded) joint

// `angle` shifted by a multiple of 360 to lie within 180 of `reference`.
double Near(double angle, double reference) {
  return angle + 360.0 * std::round((reference - angle) / 360.0);
}

Vec3 Nearest(const Vec3& xzx, const Vec3& reference) {
  return Vec3(Near(xzx.x(), reference.x()), Near(xzx.y(), reference.y()),
              Near(xzx.z(), reference.z()));
}

}  // namespace

Vec3 RotationToEulerAngles(const Mat3& r, const Vec3& reference) {
  // R e_x = (cos θ2, sin θ2 cos θ3, sin θ2 sin θ3); e_xᵀ R = (cos θ2, −sin θ2 cos θ1, sin θ2 sin
  // θ1).
  const double sin2 = std::hypot(r(1, 0), r(2, 0));
  const double theta2 = std::atan2(sin2, r(0, 0)) * kDegreesPerRadian;
  Vec3 a;
  if (sin2 > kSingular) {
    a = Vec3(std::atan2(r(0, 2), -r(0, 1)) * kDegreesPerRadian, theta2,
             std::atan2(r(2, 0), r(1, 0)) * kDegreesPerRadian);
  } else {
    // R = Rx(θ3) Rz(θ2) Rx(θ1) with Rz(θ2) = ±identity on the yz plane: keep θ3 at the
    // reference and solve the remaining twist θ1 from Rz(θ2)ᵀ Rx(θ3)ᵀ R = Rx(θ1).
    const double theta3 = reference.z();
    const Mat3 rest = RotationZ(theta2).transpose() * RotationX(theta3).transpose() * r;
    a = Vec3(std::atan2(rest(2, 1), rest(1, 1)) * kDegreesPerRadian, theta2, theta3);
  }
  const Vec3 first = Nearest(a, reference);
  const Vec3 second = Nearest(Vec3(a.x() + 180.0, -a.y(), a.z() + 180.0), reference);
  return (first - reference).squaredNorm() <= (second - reference).squaredNorm() ? first : second;
}

}  // namespace marionette::kinematics
