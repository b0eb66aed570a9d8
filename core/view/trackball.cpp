#include "core/view/trackball.h"

#include <cassert>
#include <cmath>
#include <numbers>
#include <optional>

#include "core/base/angles.h"

namespace marionette::view {
namespace {

// Mouse position to a unit vector on the arcball, camera axes (x right, y up, z to the viewer).
Vec3 OnArcball(double x, double y, double cx, double cy, double radius_pixels) {
  const Eigen::Vector2d u((x - cx) / radius_pixels, -(y - cy) / radius_pixels);
  const double r2 = u.squaredNorm();
  if (r2 >= 1.0) return Vec3(u.x(), u.y(), 0.0) / std::sqrt(r2);
  return Vec3(u.x(), u.y(), std::sqrt(1.0 - r2));
}

// The signed angle (radians, counter-clockwise positive) from a to b, both 2D, y up.
double SignedAngle(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
}

}  // namespace

Mat3 TrackballRotation(double x0, double y0, double x1, double y1, double cx, double cy,
                       double radius_pixels, const OrbitCamera& camera) {
  assert(radius_pixels > 0.0 && "trackball radius must be positive");
  const Vec3 v0 = OnArcball(x0, y0, cx, cy, radius_pixels);
  const Vec3 v1 = OnArcball(x1, y1, cx, cy, radius_pixels);
  // q = v1 · v0* for pure quaternions: (v0 · v1, v0 × v1), a unit quaternion.
  const Vec3 axis = v0.cross(v1);
  const Quat q(v0.dot(v1), axis.x(), axis.y(), axis.z());
  const Mat3 camera_to_world = camera.Orientation();
  return camera_to_world * q.normalized().toRotationMatrix() * camera_to_world.transpose();
}

double RingSweepDegrees(const Vec3& axis_world, const Vec3& pivot_world, double x0, double y0,
                        double x1, double y1, const OrbitCamera& camera, double width,
                        double height) {
  assert(axis_world.squaredNorm() > 0.0 && "rotation axis must not be zero");
  const std::optional<Vec3> centre = camera.WorldToScreen(pivot_world, width, height);
  if (!centre) return 0.0;
  // Screen offsets from the pivot with y up, so counter-clockwise on screen is positive.
  const Eigen::Vector2d a(x0 - centre->x(), centre->y() - y0);
  const Eigen::Vector2d b(x1 - centre->x(), centre->y() - y1);
  if (a.squaredNorm() == 0.0 || b.squaredNorm() == 0.0) return 0.0;
  const double towards_eye = axis_world.dot(camera.Eye() - pivot_world) >= 0.0 ? 1.0 : -1.0;
  return Degrees(towards_eye * SignedAngle(a, b));
}

Mat3 RingRotation(const Vec3& axis_world, const Vec3& pivot_world, double x0, double y0, double x1,
                  double y1, const OrbitCamera& camera, double width, double height) {
  const double degrees =
      RingSweepDegrees(axis_world, pivot_world, x0, y0, x1, y1, camera, width, height);
  if (degrees == 0.0) return Mat3::Identity();
  return Eigen::AngleAxisd(Radians(degrees), axis_world.normalized()).toRotationMatrix();
}

}  // namespace marionette::view
