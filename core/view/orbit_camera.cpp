#include "core/view/orbit_camera.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

#include "core/base/angles.h"

namespace marionette::view {
namespace {

double ClampDistance(double distance) {
  return std::clamp(distance, OrbitCamera::kMinDistance, OrbitCamera::kMaxDistance);
}

double ClampPitch(double pitch_degrees) {
  return std::clamp(pitch_degrees, -OrbitCamera::kMaxPitch, OrbitCamera::kMaxPitch);
}

// Pixel (x, y) (top-left origin, y down) to normalised device coordinates (x, y in [−1, 1], y up).
Eigen::Vector2d PixelToNdc(double x, double y, double width, double height) {
  return {2.0 * x / width - 1.0, 1.0 - 2.0 * y / height};
}

}  // namespace

OrbitCamera::OrbitCamera(const Vec3& target, double distance, double yaw_degrees,
                         double pitch_degrees)
    : target_(target) {
  SetDistance(distance);
  SetAngles(yaw_degrees, pitch_degrees);
}

void OrbitCamera::SetDistance(double distance) {
  assert(std::isfinite(distance) && "camera distance must be finite");
  distance_ = ClampDistance(distance);
}

void OrbitCamera::SetAngles(double yaw_degrees, double pitch_degrees) {
  assert(std::isfinite(yaw_degrees) && std::isfinite(pitch_degrees) && "angles must be finite");
  yaw_degrees_ = std::remainder(yaw_degrees, 360.0);
  pitch_degrees_ = ClampPitch(pitch_degrees);
}

Mat3 OrbitCamera::Orientation() const {
  // Ry(yaw) · Rx(−pitch): maps (0, 0, 1) to (sin yaw cos pitch, sin pitch, cos yaw cos pitch).
  const Eigen::AngleAxisd yaw(Radians(yaw_degrees_), Vec3::UnitY());
  const Eigen::AngleAxisd pitch(Radians(-pitch_degrees_), Vec3::UnitX());
  return (yaw * pitch).toRotationMatrix();
}

Vec3 OrbitCamera::Forward() const { return -Orientation().col(2); }

Vec3 OrbitCamera::Eye() const { return target_ + distance_ * Orientation().col(2); }

Eigen::Matrix4d OrbitCamera::View() const {
  const Mat3 world_to_camera = Orientation().transpose();
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.topLeftCorner<3, 3>() = world_to_camera;
  view.topRightCorner<3, 1>() = -world_to_camera * Eye();
  return view;
}

Eigen::Matrix4d OrbitCamera::Projection(double aspect) const {
  assert(aspect > 0.0 && "aspect ratio must be positive");
  const double f = 1.0 / std::tan(Radians(fov_y_degrees_) / 2.0);
  const double n = Near(), fr = Far();
  Eigen::Matrix4d projection = Eigen::Matrix4d::Zero();
  projection(0, 0) = f / aspect;
  projection(1, 1) = f;
  projection(2, 2) = (fr + n) / (n - fr);
  projection(2, 3) = 2.0 * fr * n / (n - fr);
  projection(3, 2) = -1.0;
  return projection;
}

void OrbitCamera::Orbit(double dx_pixels, double dy_pixels) {
  SetAngles(yaw_degrees_ - kOrbitDegreesPerPixel * dx_pixels,
            pitch_degrees_ + kOrbitDegreesPerPixel * dy_pixels);
}

void OrbitCamera::Pan(double dx_pixels, double dy_pixels, double viewport_height_pixels) {
  assert(viewport_height_pixels > 0.0 && "viewport height must be positive");
  // Moving the camera by −m along the image plane moves every point at the target's depth by +m
  // on screen; the screen's y axis points down, the camera's up.
  const double metres = MetresPerPixel(distance_, viewport_height_pixels);
  const Mat3 axes = Orientation();
  target_ += metres * (-dx_pixels * axes.col(0) + dy_pixels * axes.col(1));
}

void OrbitCamera::Zoom(double wheel_steps) {
  SetDistance(distance_ * std::pow(kZoomPerStep, wheel_steps));
}

void OrbitCamera::Frame(const Vec3& box_min, const Vec3& box_max, double aspect) {
  assert((box_min.array() <= box_max.array()).all() && "box_min must not exceed box_max");
  assert(aspect > 0.0 && "aspect ratio must be positive");
  target_ = 0.5 * (box_min + box_max);
  const double radius = 0.5 * (box_max - box_min).norm();
  if (radius == 0.0) return;
  // A sphere of radius r seen from distance d fills the half-angle asin(r / d).
  const double half_vertical = Radians(fov_y_degrees_) / 2.0;
  const double half_horizontal = std::atan(aspect * std::tan(half_vertical));
  SetDistance(radius / std::sin(std::min(half_vertical, half_horizontal)));
}

Ray OrbitCamera::ScreenRay(double x, double y, double width, double height) const {
  assert(width > 0.0 && height > 0.0 && "viewport must not be empty");
  const Eigen::Vector2d ndc = PixelToNdc(x, y, width, height);
  const double tan_half = std::tan(Radians(fov_y_degrees_) / 2.0);
  const Vec3 camera_direction(ndc.x() * tan_half * width / height, ndc.y() * tan_half, -1.0);
  return Ray{Eye(), (Orientation() * camera_direction).normalized()};
}

std::optional<Eigen::Vector3d> OrbitCamera::WorldToScreen(const Vec3& p, double width,
                                                          double height) const {
  assert(width > 0.0 && height > 0.0 && "viewport must not be empty");
  const Eigen::Vector4d clip = Projection(width / height) * View() * p.homogeneous();
  if (clip.w() <= 0.0) return std::nullopt;  // clip w = −(camera-space z)
  const Vec3 ndc = clip.head<3>() / clip.w();
  return Eigen::Vector3d(0.5 * (ndc.x() + 1.0) * width, 0.5 * (1.0 - ndc.y()) * height, ndc.z());
}

Vec3 OrbitCamera::DragOnViewPlane(const Vec3& anchor, double x, double y, double width,
                                  double height) const {
  const Vec3 forward = Forward();
  const double depth = forward.dot(anchor - Eye());
  if (depth <= 0.0) return anchor;
  const Ray ray = ScreenRay(x, y, width, height);
  return ray.At(depth / forward.dot(ray.direction));
}

double OrbitCamera::MetresPerPixel(double depth, double height) const {
  return 2.0 * depth * std::tan(Radians(fov_y_degrees_) / 2.0) / height;
}

}  // namespace marionette::view
