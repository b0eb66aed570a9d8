#include "core/kinematics/euler_angles_to_transform.h"

#include <cmath>
#include <numbers>

namespace marionette::kinematics {
namespace {

double Radians(double degrees) { return degrees * (std::numbers::pi / 180.0); }

}  // namespace

Mat3 RotationX(double degrees) {
  const double c = std::cos(Radians(degrees));
  const double s = std::sin(Radians(degrees));
  Mat3 r;
  r << 1, 0, 0,  //
      0, c, -s,  //
      0, s, c;
  return r;
}

Mat3 RotationZ(double degrees) {
  const double c = std::cos(Radians(degrees));
  const double s = std::sin(Radians(degrees));
  Mat3 r;
  r << c, -s, 0,  //
      s, c, 0,    //
      0, 0, 1;
  return r;
}

Mat3 EulerAnglesToRotation(const Vec3& xzx_degrees) {
  return RotationX(xzx_degrees.z()) * RotationZ(xzx_degrees.y()) * RotationX(xzx_degrees.x());
}

Affine EulerAnglesToTransform(const Vec3& xzx_degrees) {
  Affine t = Affine::Identity();
  t.linear() = EulerAnglesToRotation(xzx_degrees);
  return t;
}

}  // namespace marionette::kinematics
