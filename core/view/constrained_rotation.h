// Rotating one bone about its joint along a chosen axis, as Blender's R key does: the view axis,
// a free trackball, a world (global) axis or one of the bone's local axes, picked with R, X, Y
// and Z; and the new twist-bend-twist angles for a rotation about that axis.
//
// Spaces: world = the rig's posed space (metres). A bone's posed frame F · R has as columns its
// local x (along the bone, tail to tip), y and z axes in world space, where F is the rotation part
// of T_parent · rest_T (the canonical frame carried to posed space without the bone's own
// rotation) and R = R(xzx) its own rotation (DESIGN §2). Angles are degrees; a positive angle
// about an axis is a right-handed turn about it.
#pragma once

#include <string>

#include "core/base/math_types.h"

namespace marionette::view {

enum class RotateAxisKind {
  kView,       // about the line from the eye through the joint, positive towards the viewer
  kTrackball,  // free (view::TrackballRotation); no single axis
  kWorld,      // a world axis
  kLocal,      // an axis of the bone's posed frame
};

struct RotateConstraint {
  RotateAxisKind kind = RotateAxisKind::kView;
  int axis = 0;  // kWorld and kLocal: 0 = x, 1 = y, 2 = z
  bool operator==(const RotateConstraint&) const = default;
};

// After pressing the key of `axis` (0 = X, 1 = Y, 2 = Z), as in Blender: a new letter picks that
// world axis, the same letter again picks the bone's local axis, a third time goes back to the
// view axis.
RotateConstraint AfterAxisKey(const RotateConstraint& current, int axis);
// After pressing R during a rotate: the trackball, or back to the view axis from the trackball.
RotateConstraint AfterRotateKey(const RotateConstraint& current);

// "view axis", "trackball", "world X", "local Z", ...
std::string ConstraintName(const RotateConstraint& constraint);

// A bone as it was when its rotate began.
struct BoneRotationStart {
  Mat3 parent_frame = Mat3::Identity();  // F: rotation part of T_parent · rest_T
  Vec3 angles = Vec3::Zero();            // its xzx degrees
  Vec3 joint = Vec3::Zero();             // its tail, world space: the pivot
  // F · R(angles): columns are the bone's local x, y, z axes in world space.
  Mat3 PosedFrame() const;
};

// The unit world axis of `constraint` for `bone` seen from `eye` (world space); the constraint
// must not be the trackball. The view axis points from the joint towards the eye, so a positive
// angle about it turns counter-clockwise on screen.
Vec3 ConstraintAxis(const RotateConstraint& constraint, const BoneRotationStart& bone,
                    const Vec3& eye);

// The bone's new xzx degrees after the world rotation `world` about its joint: the local rotation
// R' = Fᵀ · world · F · R(start), as angles nearest to `reference` (the previous angles of the
// same drag, so that turns beyond 180° are not wrapped).
Vec3 AnglesAfterWorldRotation(const BoneRotationStart& bone, const Mat3& world,
                              const Vec3& reference);

// The bone's new xzx degrees after turning it by `degrees` about `constraint`'s axis (not the
// trackball). About the local x axis this is exactly the twist θ1 + degrees (R' = R · Rx), which
// keeps the bend and the outer twist even where the angles are not unique (θ2 = 0); otherwise
// AnglesAfterWorldRotation with reference `reference`.
Vec3 AnglesAfterAxisRotation(const BoneRotationStart& bone, const RotateConstraint& constraint,
                             double degrees, const Vec3& eye, const Vec3& reference);

}  // namespace marionette::view
