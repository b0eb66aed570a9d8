// gMock matchers for geometry in tests: points, transforms and rotations within a tolerance,
// with a message that prints both values and the distance.
//   EXPECT_THAT(tip, IsNearPoint(Vec3(0, 2, 0), 1e-12));
//   EXPECT_THAT(T, IsNearTransform(expected, 1e-12));   // largest entry difference, 3x4 part
//   EXPECT_THAT(q, IsNearRotation(expected, 1e-12));    // q and −q are the same rotation
#pragma once

#include <gmock/gmock.h>

#include <algorithm>
#include <ostream>

#include "core/base/math_types.h"

namespace marionette::testing {

// The largest difference between the entries of the top 3 rows of two affine maps.
inline double TransformDistance(const Affine& a, const Affine& b) {
  return (a.matrix().topRows<3>() - b.matrix().topRows<3>()).cwiseAbs().maxCoeff();
}

// The distance between two rotations as unit quaternions, q and −q being one rotation:
// min(‖a − b‖, ‖a + b‖) over the normalised coefficients.
inline double RotationDistance(const Quat& a, const Quat& b) {
  const Eigen::Vector4d x = a.normalized().coeffs(), y = b.normalized().coeffs();
  return std::min((x - y).norm(), (x + y).norm());
}

MATCHER_P2(IsNearPoint, expected, tolerance,
           "is within " + ::testing::PrintToString(tolerance) + " of (" +
               ::testing::PrintToString(Vec3(expected).transpose()) + ")") {
  const double distance = (Vec3(arg) - Vec3(expected)).norm();
  *result_listener << "(" << Vec3(arg).transpose() << "), at distance " << distance;
  return distance <= tolerance;
}

MATCHER_P2(IsNearTransform, expected, tolerance,
           "has every entry within " + ::testing::PrintToString(tolerance) + " of the transform") {
  const double distance = TransformDistance(arg, expected);
  *result_listener << "whose largest entry difference is " << distance << "\nactual:\n"
                   << arg.matrix() << "\nexpected:\n"
                   << Affine(expected).matrix();
  return distance <= tolerance;
}

MATCHER_P2(IsNearRotation, expected, tolerance,
           "is the rotation within " + ::testing::PrintToString(tolerance) + " of (" +
               ::testing::PrintToString(Quat(expected).coeffs().transpose()) +
               ") or its negation") {
  const double distance = RotationDistance(arg, expected);
  *result_listener << "(" << Quat(arg).coeffs().transpose() << "), at distance " << distance;
  return distance <= tolerance;
}

}  // namespace marionette::testing
