#include "app/tools/rotate_tool.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/base/angles.h"
#include "core/kinematics/euler_angles_to_transform.h"
#include "core/view/trackball.h"

namespace marionette::app {
namespace {

constexpr int kRingPoints = 96;
constexpr double kTrackballShare = 0.35;  // of the smaller viewport side, as the left-drag rotate
constexpr double kAxisLinePixels = 2000;  // half the length of the drawn constraint axis
constexpr std::array<const char*, 3> kChannelNames = {"theta1 twist", "theta2 bend",
                                                      "theta3 twist"};
// Blender's axis colours (X red, Y green, Z blue), and what shows a limit holding the rotation.
const std::array<render::Color, 3> kAxisColors = {render::Color(0.96F, 0.22F, 0.32F, 1.0F),
                                                  render::Color(0.55F, 0.86F, 0.0F, 1.0F),
                                                  render::Color(0.16F, 0.56F, 1.0F, 1.0F)};
const render::Color kViewRingColor{0.92F, 0.92F, 0.92F, 1.0F};
const render::Color kLimitColor{1.0F, 0.85F, 0.0F, 1.0F};

render::Color Dimmed(const render::Color& c) {
  return render::Color(0.45F * c[0], 0.45F * c[1], 0.45F * c[2], c[3]);
}

// The character a numeric-entry key types ('\0' for none): digits, '-' and '.', keypad too.
char TypedCharacter(int key) {
  if (key >= GLFW_KEY_0 && key <= GLFW_KEY_9) return static_cast<char>('0' + key - GLFW_KEY_0);
  if (key >= GLFW_KEY_KP_0 && key <= GLFW_KEY_KP_9) {
    return static_cast<char>('0' + key - GLFW_KEY_KP_0);
  }
  if (key == GLFW_KEY_MINUS || key == GLFW_KEY_KP_SUBTRACT) return '-';
  if (key == GLFW_KEY_PERIOD || key == GLFW_KEY_KP_DECIMAL) return '.';
  return '\0';
}

double MetresPerPixelAt(const Vec3& p, const view::OrbitCamera& camera, double height) {
  const double depth = std::max((p - camera.Eye()).dot(camera.Forward()), camera.Near());
  return camera.MetresPerPixel(depth, height);
}

// The ring as ribbons: its front half in `color`, its back half dimmed (Blender hides it).
void AddRing(const view::Ring& ring, const view::OrbitCamera& camera, const render::Color& color,
             double width, std::vector<render::StripDrawing>* out) {
  const std::vector<Vec3> points = view::RingPoints(ring, kRingPoints);
  const size_t n = points.size();
  std::vector<bool> front(n);
  for (size_t i = 0; i < n; ++i) {
    front[i] = view::OnFrontHalf(ring, 0.5 * (points[i] + points[(i + 1) % n]), camera.Eye());
  }
  if (std::all_of(front.begin(), front.end(), [](bool f) { return f; })) {
    out->push_back({points, true, width, color});
    return;
  }
  size_t start = 0;  // a segment where the half changes, so that runs do not wrap
  while (front[start] == front[(start + n - 1) % n]) ++start;
  for (size_t k = 0; k < n;) {
    const bool half = front[(start + k) % n];
    render::StripDrawing strip{
        {points[(start + k) % n]}, false, half ? width : 0.6 * width, half ? color : Dimmed(color)};
    for (; k < n && front[(start + k) % n] == half; ++k) {
      strip.points.push_back(points[(start + k + 1) % n]);
    }
    out->push_back(std::move(strip));
  }
}

std::string FormatDegrees(double degrees) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.1f°", degrees);
  return text;
}

}  // namespace

bool RotateTool::BeginModal(edit::Editor& editor, double x, double y) {
  const int bone = editor.selection().active_bone();
  if (bone < 0 || editor.dragging() || active()) return false;
  Begin(editor, bone, x, y);
  session_->modal = true;
  return true;
}

bool RotateTool::BeginRingDrag(edit::Editor& editor, const RotateView& view, double x, double y) {
  const std::vector<view::Ring> rings = IdleRings(editor, view);
  const int ring = view::PickRing(rings, *view.camera, x, y, view.width, view.height,
                                  kRingPickPixels, kRingPoints);
  if (ring < 0) return false;
  Begin(editor, editor.selection().active_bone(), x, y);
  session_->constraint = {view::RotateAxisKind::kLocal, ring};
  // The grabbed point: the ring's point nearest the press on screen.
  double nearest = 1e300;
  for (const Vec3& p : view::RingPoints(rings[static_cast<size_t>(ring)], kRingPoints)) {
    const std::optional<Eigen::Vector3d> s = view.camera->WorldToScreen(p, view.width, view.height);
    if (s && std::hypot(s->x() - x, s->y() - y) < nearest) {
      nearest = std::hypot(s->x() - x, s->y() - y);
      session_->grab = p;
    }
  }
  return true;
}

void RotateTool::Begin(edit::Editor& editor, int bone, double x, double y) {
  const rig::Bone& b = editor.document().rig().skeleton.bone(bone);
  const AffineList transforms = editor.CurrentTransforms();
  const Affine parent =
      b.parent < 0 ? Affine::Identity() : transforms[static_cast<size_t>(b.parent)];
  Session s;
  s.bone = bone;
  s.start.parent_frame = (parent * b.rest_T).linear();
  s.start.angles = editor.CurrentPose()[static_cast<size_t>(bone)];
  s.start.joint = parent * b.rest_T.translation();
  s.start_x = s.last_x = x;
  s.start_y = s.last_y = y;
  s.requested = s.start.angles;
  session_ = std::move(s);
  drag_.Begin(editor, [&] { editor.BeginRotate(bone); });
}

void RotateTool::Update(edit::Editor& editor, const RotateView& view, const RotateInput& input) {
  if (!active()) return;
  if (!drag_.Hold(editor, false)) {  // closed elsewhere
    session_.reset();
    return;
  }
  KeyResult result = KeyResult::kGoOn;
  for (size_t k = 0; k < input.keys.size() && result == KeyResult::kGoOn; ++k) {
    result = HandleKey(input.keys[k]);
  }
  if (result == KeyResult::kCancel || (result == KeyResult::kGoOn && input.right_clicked)) {
    Cancel(editor);
    return;
  }
  FollowMouse(view, input.x, input.y);
  Apply(editor, view, input.x, input.y);
  const bool release = session_->modal ? input.left_clicked : !input.left_down;
  if (result == KeyResult::kConfirm || release) Confirm(editor);
}

RotateTool::KeyResult RotateTool::HandleKey(const KeyPress& key) {
  if (key.key == GLFW_KEY_ESCAPE) return KeyResult::kCancel;
  Session& s = *session_;
  if (!s.modal || key.ctrl || key.alt) return KeyResult::kGoOn;  // a ring drag takes only Esc
  if (key.key == GLFW_KEY_ENTER || key.key == GLFW_KEY_KP_ENTER) return KeyResult::kConfirm;
  if (key.key == GLFW_KEY_BACKSPACE) {
    s.typed.Backspace();
  } else if (key.repeat || key.shift) {
    return KeyResult::kGoOn;
  } else if (key.key == GLFW_KEY_R) {
    s.constraint = view::AfterRotateKey(s.constraint);
    s.typed.Clear();
  } else if (key.key >= GLFW_KEY_X && key.key <= GLFW_KEY_Z) {
    s.constraint = view::AfterAxisKey(s.constraint, key.key - GLFW_KEY_X);
  } else if (const char c = TypedCharacter(key.key);
             c != '\0' && s.constraint.kind != view::RotateAxisKind::kTrackball) {
    s.typed.Type(c);
  }
  return KeyResult::kGoOn;
}

void RotateTool::FollowMouse(const RotateView& view, double x, double y) {
  Session& s = *session_;
  if (s.typed.empty()) {
    const Vec3 towards_eye = view.camera->Eye() - s.start.joint;
    if (towards_eye.squaredNorm() > 0) {
      s.sweep += view::RingSweepDegrees(towards_eye, s.start.joint, s.last_x, s.last_y, x, y,
                                        *view.camera, view.width, view.height);
    }
  }
  s.last_x = x;
  s.last_y = y;
}

Vec3 RotateTool::Axis(const RotateView& view) const {
  return view::ConstraintAxis(session_->constraint, session_->start, view.camera->Eye());
}

void RotateTool::Apply(edit::Editor& editor, const RotateView& view, double x, double y) {
  Session& s = *session_;
  const Vec3 eye = view.camera->Eye();
  Vec3 angles;
  if (s.constraint.kind == view::RotateAxisKind::kTrackball) {
    const std::optional<Eigen::Vector3d> c =
        view.camera->WorldToScreen(s.start.joint, view.width, view.height);
    const double cx = c ? c->x() : view.width / 2, cy = c ? c->y() : view.height / 2;
    const double radius = kTrackballShare * std::min(view.width, view.height);
    const Mat3 world =
        view::TrackballRotation(s.start_x, s.start_y, x, y, cx, cy, radius, *view.camera);
    s.degrees = Degrees(Eigen::AngleAxisd(world).angle());
    angles = view::AnglesAfterWorldRotation(s.start, world, s.requested);
  } else {
    const Vec3 axis = Axis(view);
    const double facing = axis.dot(eye - s.start.joint) >= 0 ? 1.0 : -1.0;
    s.degrees = s.typed.value().value_or(facing * s.sweep);
    angles = view::AnglesAfterAxisRotation(s.start, s.constraint, s.degrees, eye, s.requested);
  }
  editor.UpdateRotate(angles);
  s.requested = angles;
  const Vec3 shown = editor.CurrentPose()[static_cast<size_t>(s.bone)];
  s.held.clear();
  for (int c = 0; c < 3; ++c) {
    if (std::abs(shown[c] - angles[c]) <= 1e-9) continue;
    s.held += (s.held.empty() ? "" : ", ") + std::string(kChannelNames[static_cast<size_t>(c)]) +
              " at " + FormatDegrees(shown[c]);
  }
}

void RotateTool::Confirm(edit::Editor& editor) {
  drag_.End(editor);
  session_.reset();
}

void RotateTool::Cancel(edit::Editor& editor) {
  drag_.Hold(editor, true);
  drag_ = ItemDrag();
  session_.reset();
}

std::vector<view::Ring> RotateTool::IdleRings(const edit::Editor& editor,
                                              const RotateView& view) const {
  const int bone = editor.selection().active_bone();
  if (bone < 0 || editor.dragging() || active()) return {};
  const rig::Bone& b = editor.document().rig().skeleton.bone(bone);
  const Affine frame = editor.CurrentTransforms()[static_cast<size_t>(bone)] * b.rest_T;
  const std::array<view::Ring, 3> rings = view::AxisRings(
      frame.translation(), frame.linear(), kRingRadiusPixels, *view.camera, view.height);
  return {rings.begin(), rings.end()};
}

std::vector<RingOnScreen> RotateTool::RingsOnScreen(const edit::Editor& editor,
                                                    const RotateView& view) const {
  const std::vector<view::Ring> rings = IdleRings(editor, view);
  std::vector<RingOnScreen> out;
  for (int i = 0; i < static_cast<int>(rings.size()); ++i) {
    RingOnScreen ring;
    ring.axis = i;
    const std::optional<Eigen::Vector2d> grab =
        view::RingGrabPoint(rings, i, *view.camera, view.width, view.height, kRingPoints);
    ring.grabbable = grab.has_value();
    if (grab) {
      ring.grab_x = grab->x();
      ring.grab_y = grab->y();
    }
    out.push_back(ring);
  }
  return out;
}

void RotateTool::AddDrawings(const edit::Editor& editor, const RotateView& view, bool show_idle,
                             render::SceneFrame* frame) const {
  const view::OrbitCamera& camera = *view.camera;
  if (!active()) {
    if (!show_idle) return;
    const std::vector<view::Ring> rings = IdleRings(editor, view);
    for (size_t i = 0; i < rings.size(); ++i) {
      const double mpp = MetresPerPixelAt(rings[i].centre, camera, view.height);
      AddRing(rings[i], camera, kAxisColors[i], 2.0 * mpp, &frame->gizmo);
    }
    return;
  }
  const Session& s = *session_;
  const Vec3& joint = s.start.joint;
  const double mpp = MetresPerPixelAt(joint, camera, view.height);
  const bool trackball = s.constraint.kind == view::RotateAxisKind::kTrackball;
  const bool along_axis = s.constraint.kind == view::RotateAxisKind::kWorld ||
                          s.constraint.kind == view::RotateAxisKind::kLocal;
  const render::Color axis_color =
      along_axis ? kAxisColors[static_cast<size_t>(s.constraint.axis)] : kViewRingColor;
  const render::Color color = at_limit() ? kLimitColor : axis_color;
  const Vec3 axis = trackball ? Vec3(camera.Orientation().col(2)) : Axis(view);
  const double radius_pixels =
      trackball ? kTrackballShare * std::min(view.width, view.height) : kRingRadiusPixels;
  AddRing({joint, axis, radius_pixels * mpp}, camera, color, (trackball ? 1.5 : 3.0) * mpp,
          &frame->gizmo);
  if (along_axis && s.modal) {  // the constraint line through the joint, as Blender draws it
    frame->gizmo.push_back(
        {{joint - kAxisLinePixels * mpp * axis, joint + kAxisLinePixels * mpp * axis},
         false,
         1.5 * mpp,
         Dimmed(axis_color)});
  }
  if (!s.modal) {  // the ring drag's needles: where it was grabbed and where it is now
    const Mat3 turn = Eigen::AngleAxisd(Radians(s.degrees), axis).toRotationMatrix();
    const Vec3 now = joint + turn * (s.grab - joint);
    frame->gizmo.push_back({{joint, s.grab}, false, 1.5 * mpp, Dimmed(color)});
    frame->gizmo.push_back({{joint, now}, false, 2.0 * mpp, color});
  }
}

std::string RotateTool::axis_name() const {
  return active() ? view::ConstraintName(session_->constraint) : "";
}

std::string RotateTool::Status(const edit::Editor& editor) const {
  if (!active()) return "";
  const Session& s = *session_;
  std::string status = "Rotate " + editor.document().rig().skeleton.bone(s.bone).name + ": ";
  status += s.typed.empty() ? FormatDegrees(s.degrees) : s.typed.text() + "|°";
  status += s.constraint.kind == view::RotateAxisKind::kTrackball ? " trackball"
                                                                  : " about " + axis_name();
  return at_limit() ? status + ", at limit (" + s.held + ")" : status;
}

std::string RotateTool::KeyHelp() const {
  if (!active()) return "";
  if (!session_->modal) return "release to confirm, Esc cancel";
  if (session_->constraint.kind == view::RotateAxisKind::kTrackball) {
    return "R view axis, X/Y/Z axis, Enter confirm, Esc cancel";
  }
  return "X/Y/Z axis, R trackball, type degrees, Enter confirm, Esc cancel";
}

std::string RotateTool::Hint(const edit::Editor& editor) const {
  return active() ? Status(editor) + "  (" + KeyHelp() + ")" : "";
}

}  // namespace marionette::app
