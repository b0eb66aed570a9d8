#include "core/kinematics/euler_angles_to_transform.h"

#include <cmath>
#include <numbers>

#include "core/base/angles.h"

namespace marionette::kinematics {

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
  // Rx(θ3) · Rz(θ2) · Rx(θ1) multiplied out (the same as the three matrices, fewer operations).
  const double c1 = std::cos(Radians(xzx_degrees.x())), s1 = std::sin(Radians(xzx_degrees.x()));
  const double c2 = std::cos(Radians(xzx_degrees.y())), s2 = std::sin(Radians(xzx_degrees.y()));
  const double c3 = std::cos(Radians(xzx_degrees.z())), s3 = std::sin(Radians(xzx_degrees.z()));
  Mat3 r;
  r << c2, -s2 * c1, s2 * s1,                                    //
      c3 * s2, c3 * c2 * c1 - s3 * s1, -c3 * c2 * s1 - s3 * c1,  //
      s3 * s2, s3 * c2 * c1 + c3 * s1, -s3 * c2 * s1 + c3 * c1;
  return r;
}

Affine EulerAnglesToTransform(const Vec3& xzx_degrees) {
  Affine t = Affine::Identity();
  t.linear() = EulerAnglesToRotation(xzx_degrees);
  return t;
}

}  // namespace marionette::kinematics
