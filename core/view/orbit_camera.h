// OrbitCamera: a perspective camera that orbits, pans and zooms about a target point, and the
// mapping between world space and viewport pixels (GL-free; the app uploads View()/Projection()).
//
// World space is the rig's rest/posed space: metres, +y up. Camera space follows OpenGL: x to the
// right of the image, y up, the camera looks down −z. Angles are degrees.
//
// Placement: the camera sits at Eye() = target + distance · (sin yaw · cos pitch, sin pitch,
// cos yaw · cos pitch) and looks at the target. yaw = pitch = 0 looks from +z towards −z; positive
// yaw moves the camera towards +x (a right-handed turn about +y); positive pitch puts the camera
// above the target looking down. Pitch is clamped to [−89, 89] so the view never flips.
//
// Pixels: viewport coordinates are continuous, with (0, 0) the top-left corner of the viewport,
// x to the right and y down (as GLFW and ImGui report the mouse), (width, height) the bottom-right
// corner and (width / 2, height / 2) the centre, where the target appears. The aspect ratio is
// width / height.
//
// Clipping planes follow the distance: near = distance / 100, far = distance · 100 (far/near =
// 1e4). Everything within 0.99 · distance of the target is therefore drawn, which covers a box
// framed by Frame() with room to spare.
#pragma once

#include <optional>

#include "core/base/math_types.h"
#include "core/view/ray.h"

namespace marionette::view {

class OrbitCamera {
 public:
  static constexpr double kMinDistance = 1e-3;  // metres
  static constexpr double kMaxDistance = 1e4;   // metres
  static constexpr double kMaxPitch = 89.0;     // degrees; pitch is in [−89, 89]
  static constexpr double kOrbitDegreesPerPixel = 0.3;
  static constexpr double kZoomPerStep = 0.85;      // distance factor per wheel step
  static constexpr double kNearPerDistance = 0.01;  // near = 0.01 · distance
  static constexpr double kFarPerDistance = 100.0;  // far = 100 · distance

  // Target at the origin, 5 m away, yaw = pitch = 0, vertical field of view 35°.
  OrbitCamera() = default;
  // `distance` is clamped to [kMinDistance, kMaxDistance], `pitch_degrees` to [−89, 89].
  OrbitCamera(const Vec3& target, double distance, double yaw_degrees, double pitch_degrees);

  const Vec3& target() const { return target_; }
  double distance() const { return distance_; }
  double yaw_degrees() const { return yaw_degrees_; }
  double pitch_degrees() const { return pitch_degrees_; }
  double fov_y_degrees() const { return fov_y_degrees_; }
  double Near() const { return kNearPerDistance * distance_; }
  double Far() const { return kFarPerDistance * distance_; }

  // Clamped to [kMinDistance, kMaxDistance].
  void SetDistance(double distance);
  // Yaw is kept in [−180, 180] (the same direction), pitch clamped to [−89, 89].
  void SetAngles(double yaw_degrees, double pitch_degrees);

  // Camera position, world space.
  Vec3 Eye() const;
  // Camera-to-world rotation: its columns are the camera's right (+x), up (+y) and back (+z,
  // from the target towards the eye) axes in world space.
  Mat3 Orientation() const;
  // Unit viewing direction (from the eye towards the target), world space: −Orientation().col(2).
  Vec3 Forward() const;

  // World -> camera space (rigid; OpenGL convention, the camera looks down −z).
  Eigen::Matrix4d View() const;
  // Camera -> OpenGL clip space: symmetric perspective (gluPerspective) with the vertical field
  // of view, `aspect` = width / height > 0, NDC depth −1 at the near plane and +1 at the far plane.
  Eigen::Matrix4d Projection(double aspect) const;

  // Mouse drag by (dx, dy) pixels (y down): yaw −= 0.3 · dx, pitch += 0.3 · dy. As in Blender the
  // scene follows the mouse: dragging right turns the side nearest the viewer to the right (the
  // camera circles to its left), dragging down tilts the near side down (the camera rises).
  void Orbit(double dx_pixels, double dy_pixels);
  // Mouse drag by (dx, dy) pixels (y down) in a viewport `viewport_height_pixels` high: moves the
  // target parallel to the image plane so that points at the target's depth move by exactly
  // (dx, dy) pixels on screen: the point under the cursor stays under the cursor.
  void Pan(double dx_pixels, double dy_pixels, double viewport_height_pixels);
  // distance · 0.85^wheel_steps, clamped to [kMinDistance, kMaxDistance]; positive = closer.
  void Zoom(double wheel_steps);

  // Looks at the centre of the axis-aligned box [box_min, box_max] (world space, box_min ≤
  // box_max per axis) from the current yaw and pitch, at the distance at which the box's
  // bounding sphere (radius = half the diagonal) just fits both the vertical and the horizontal
  // field of view for `aspect` = width / height. A point-sized box keeps the current distance.
  void Frame(const Vec3& box_min, const Vec3& box_max, double aspect);

  // The ray from the eye through viewport pixel (x, y) (continuous, top-left origin, y down) of a
  // width × height viewport. World space, unit direction.
  Ray ScreenRay(double x, double y, double width, double height) const;
  // The viewport position of world point p: (x pixels, y pixels, NDC depth in [−1, 1] for points
  // between the near and far planes). Nothing when p is not in front of the camera (camera-space
  // z ≥ 0). Points outside the viewport or the clipping range are still returned.
  std::optional<Eigen::Vector3d> WorldToScreen(const Vec3& p, double width, double height) const;
  // The world point under pixel (x, y) on the plane through `anchor` parallel to the image plane
  // (the anchor's depth is kept): how an IK target is dragged. An anchor not in front of the
  // camera is returned unchanged.
  Vec3 DragOnViewPlane(const Vec3& anchor, double x, double y, double width, double height) const;
  // World-space length of one pixel at camera depth `depth` (metres along Forward()) in a
  // viewport `height` pixels high: how big to draw a marker of constant screen size.
  double MetresPerPixel(double depth, double height) const;

 private:
  Vec3 target_ = Vec3::Zero();
  double distance_ = 5.0;
  double yaw_degrees_ = 0.0;
  double pitch_degrees_ = 0.0;
  double fov_y_degrees_ = 35.0;
};

}  // namespace marionette::view
