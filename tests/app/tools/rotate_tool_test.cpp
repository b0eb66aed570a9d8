// The viewport's rotate tool driven by synthetic frames of input (no window): the R-key modal
// rotate and the ring drag, through a real edit::Editor.
#include "app/tools/rotate_tool.h"

#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/kinematics/euler_angles_to_transform.h"
#include "core/kinematics/forward_kinematics.h"
#include "core/kinematics/transformed_tips.h"
#include "tests/support/rig_builders.h"

namespace marionette::app {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kWidth = 800, kHeight = 600;
const Vec3 kPosed(10, 25, -5);  // bone 1's angles in the test's pose, degrees

// Two bones along +x (0 → 1 → 2 m); bone 1 posed at kPosed, its channels free within ±400°
// except θ1, which stops at `theta1_max`.
std::unique_ptr<edit::Editor> ArmEditor(double theta1_max = 400) {
  rig::Rig rig;
  std::vector<rig::Bone> bones = {testing::MakeBone(-1, Vec3::Zero(), 1.0),
                                  testing::MakeBone(0, Vec3(1, 0, 0), 1.0)};
  bones[1].xzx_min = Vec3::Constant(-400);
  bones[1].xzx_max = Vec3(theta1_max, 400, 400);
  rig.skeleton = rig::Skeleton::Create(bones, "arm").value();
  edit::DocumentState state;
  state.pose_override = {Vec3::Zero(), kPosed};
  auto editor = std::make_unique<edit::Editor>(
      std::make_unique<edit::Document>(std::move(rig), state, "arm.keys.json"));
  editor->selection().bones = {1};
  return editor;
}

// Looking down −z at bone 1's joint (1, 0, 0), which is at the middle of the view (400, 300).
const view::OrbitCamera& Camera() {
  static const view::OrbitCamera camera(Vec3(1, 0, 0), 5.0, 0.0, 0.0);
  return camera;
}
RotateView Area() { return {&Camera(), kWidth, kHeight}; }

// The mouse `radius` pixels from the joint's screen position at `degrees` counter-clockwise.
RotateInput MouseAt(double degrees, double radius = 100) {
  RotateInput input;
  input.x = 400 + radius * std::cos(degrees * kDeg);
  input.y = 300 - radius * std::sin(degrees * kDeg);
  return input;
}

RotateInput Keys(std::vector<int> keys, const RotateInput& mouse = MouseAt(0)) {
  RotateInput input = mouse;
  for (int key : keys) input.keys.push_back({key, false, false, false, false});
  return input;
}

Vec3 Tip(const edit::Editor& editor, int bone) {
  return kinematics::TransformedTips(editor.document().rig().skeleton,
                                     editor.CurrentTransforms())[static_cast<size_t>(bone)];
}

Mat3 AxisAngle(double degrees, const Vec3& axis) {
  return Eigen::AngleAxisd(degrees * kDeg, axis.normalized()).toRotationMatrix();
}

TEST(RotateTool, RThenXXThirtyEnterTwistsByExactlyThirtyInOneStep) {
  std::unique_ptr<edit::Editor> editor = ArmEditor();
  RotateTool tool;
  ASSERT_TRUE(tool.BeginModal(*editor, 500, 300));
  EXPECT_TRUE(tool.modal());
  EXPECT_TRUE(editor->dragging());
  tool.Update(*editor, Area(), Keys({GLFW_KEY_X}));
  EXPECT_EQ(tool.axis_name(), "world X");
  tool.Update(*editor, Area(), Keys({GLFW_KEY_X, GLFW_KEY_3, GLFW_KEY_0}));
  EXPECT_EQ(tool.axis_name(), "local X");
  EXPECT_EQ(tool.degrees(), 30);
  EXPECT_EQ(tool.Hint(*editor),
            "Rotate bone_1: 30|° about local X  (X/Y/Z axis, R trackball, type degrees, Enter "
            "confirm, Esc cancel)");
  tool.Update(*editor, Area(), Keys({GLFW_KEY_ENTER}));
  EXPECT_FALSE(tool.active());
  EXPECT_FALSE(editor->dragging());
  // θ1 + 30 exactly: R' = R · Rx(30°).
  EXPECT_EQ(editor->CurrentPose()[1], kPosed + Vec3(30, 0, 0));
  EXPECT_TRUE(
      kinematics::EulerAnglesToRotation(editor->CurrentPose()[1])
          .isApprox(kinematics::EulerAnglesToRotation(kPosed) * kinematics::RotationX(30), 1e-12));
  EXPECT_EQ(editor->history().Labels(), std::vector<std::string>{"Rotate bone_1"});
  ASSERT_TRUE(editor->Undo());
  EXPECT_EQ(editor->CurrentPose()[1], kPosed);
}

TEST(RotateTool, TypedNinetyAboutWorldZTurnsTheTipAboutTheJoint) {
  std::unique_ptr<edit::Editor> editor = ArmEditor();
  const Vec3 joint(1, 0, 0), tip = Tip(*editor, 1);
  RotateTool tool;
  ASSERT_TRUE(tool.BeginModal(*editor, 500, 300));
  tool.Update(*editor, Area(), Keys({GLFW_KEY_Z, GLFW_KEY_9, GLFW_KEY_0, GLFW_KEY_KP_ENTER}));
  EXPECT_FALSE(tool.active());
  EXPECT_TRUE(Tip(*editor, 1).isApprox(joint + AxisAngle(90, Vec3::UnitZ()) * (tip - joint), 1e-9))
      << Tip(*editor, 1).transpose();
  EXPECT_EQ(Tip(*editor, 0), Vec3(1, 0, 0));  // the parent stays
}

TEST(RotateTool, TheMouseTurnsTheBoneAboutTheViewAxisPastHalfATurn) {
  std::unique_ptr<edit::Editor> editor = ArmEditor();
  const Vec3 joint(1, 0, 0), tip = Tip(*editor, 1);
  RotateTool tool;
  ASSERT_TRUE(tool.BeginModal(*editor, MouseAt(0).x, MouseAt(0).y));
  for (int step = 1; step <= 10; ++step) tool.Update(*editor, Area(), MouseAt(20.0 * step));
  // 200° counter-clockwise on screen, accumulated over the moves: +200° about the axis towards
  // the eye (+z here).
  EXPECT_NEAR(tool.degrees(), 200, 1e-9);
  EXPECT_EQ(tool.axis_name(), "view axis");
  EXPECT_FALSE(tool.at_limit());
  const Vec3 expected = joint + AxisAngle(200, Vec3::UnitZ()) * (tip - joint);
  EXPECT_TRUE(Tip(*editor, 1).isApprox(expected, 1e-9)) << Tip(*editor, 1).transpose();
  RotateInput click = MouseAt(200);
  click.left_clicked = click.left_down = true;
  tool.Update(*editor, Area(), click);
  EXPECT_FALSE(tool.active());
  EXPECT_EQ(editor->history().Labels().size(), 1U);
}

TEST(RotateTool, EscAndRightClickRestoreTheExactPose) {
  for (bool escape : {true, false}) {
    std::unique_ptr<edit::Editor> editor = ArmEditor();
    const std::vector<Vec3> before = editor->CurrentPose();
    RotateTool tool;
    ASSERT_TRUE(tool.BeginModal(*editor, MouseAt(0).x, MouseAt(0).y));
    tool.Update(*editor, Area(), MouseAt(35));
    EXPECT_NE(editor->CurrentPose(), before);
    RotateInput cancel = escape ? Keys({GLFW_KEY_ESCAPE}, MouseAt(40)) : MouseAt(40);
    cancel.right_clicked = !escape;
    tool.Update(*editor, Area(), cancel);
    EXPECT_FALSE(tool.active());
    EXPECT_FALSE(editor->dragging());
    EXPECT_EQ(editor->CurrentPose(), before);
    EXPECT_TRUE(editor->history().Labels().empty());
  }
}

TEST(RotateTool, KeysPickTheAxisAndTheTrackball) {
  std::unique_ptr<edit::Editor> editor = ArmEditor();
  RotateTool tool;
  ASSERT_TRUE(tool.BeginModal(*editor, 500, 300));
  const std::vector<std::pair<int, std::string>> steps = {
      {GLFW_KEY_Y, "world Y"},   {GLFW_KEY_Y, "local Y"},   {GLFW_KEY_Y, "view axis"},
      {GLFW_KEY_Z, "world Z"},   {GLFW_KEY_X, "world X"},   {GLFW_KEY_R, "trackball"},
      {GLFW_KEY_R, "view axis"}, {GLFW_KEY_R, "trackball"}, {GLFW_KEY_Z, "world Z"}};
  for (const auto& [key, name] : steps) {
    tool.Update(*editor, Area(), Keys({key}));
    EXPECT_EQ(tool.axis_name(), name);
  }
  // Modifiers and auto-repeat do not pick axes; Shift+Z stays world Z.
  RotateInput shifted = Keys({});
  shifted.keys.push_back({GLFW_KEY_Z, false, true, false, false});
  shifted.keys.push_back({GLFW_KEY_Z, false, false, false, true});
  tool.Update(*editor, Area(), shifted);
  EXPECT_EQ(tool.axis_name(), "world Z");
}

TEST(RotateTool, ATypedAngleHoldsUntilItIsErased) {
  std::unique_ptr<edit::Editor> editor = ArmEditor();
  RotateTool tool;
  ASSERT_TRUE(tool.BeginModal(*editor, MouseAt(0).x, MouseAt(0).y));
  tool.Update(*editor, Area(), MouseAt(10));
  tool.Update(*editor, Area(),
              Keys({GLFW_KEY_4, GLFW_KEY_PERIOD, GLFW_KEY_5, GLFW_KEY_MINUS}, MouseAt(20)));
  EXPECT_EQ(tool.degrees(), -4.5);
  tool.Update(*editor, Area(), MouseAt(60));  // the mouse is ignored
  EXPECT_EQ(tool.degrees(), -4.5);
  tool.Update(*editor, Area(),
              Keys({GLFW_KEY_BACKSPACE, GLFW_KEY_BACKSPACE, GLFW_KEY_BACKSPACE, GLFW_KEY_BACKSPACE},
                   MouseAt(60)));
  // Erased: the mouse again, from where it was before the typing (10° plus nothing since).
  EXPECT_NEAR(tool.degrees(), 10, 1e-9);
  tool.Update(*editor, Area(), MouseAt(25));
  EXPECT_NEAR(tool.degrees(), 10 + (25 - 60), 1e-9);
}

TEST(RotateTool, ALimitHoldsTheRotationAndTheHintSaysSo) {
  std::unique_ptr<edit::Editor> editor = ArmEditor(/*theta1_max=*/20);
  RotateTool tool;
  ASSERT_TRUE(tool.BeginModal(*editor, 500, 300));
  tool.Update(*editor, Area(), Keys({GLFW_KEY_X, GLFW_KEY_X, GLFW_KEY_5}));
  EXPECT_FALSE(tool.at_limit());  // 10 + 5 ≤ 20
  tool.Update(*editor, Area(), Keys({GLFW_KEY_0}));
  EXPECT_TRUE(tool.at_limit());  // 10 + 50 > 20
  EXPECT_NE(tool.Hint(*editor).find("50|° about local X, at limit (theta1 twist at 20.0°)"),
            std::string::npos)
      << tool.Hint(*editor);
  EXPECT_EQ(editor->CurrentPose()[1], Vec3(20, 25, -5));
}

TEST(RotateTool, DraggingARingTurnsAboutItsLocalAxisInOneStep) {
  std::unique_ptr<edit::Editor> editor = ArmEditor();
  const std::vector<Vec3> before = editor->CurrentPose();
  RotateTool tool;
  const std::vector<view::Ring> rings = tool.IdleRings(*editor, Area());
  ASSERT_EQ(rings.size(), 3U);
  const Mat3 frame =
      (editor->CurrentTransforms()[1] * editor->document().rig().skeleton.bone(1).rest_T).linear();
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(rings[static_cast<size_t>(i)].axis.isApprox(frame.col(i), 1e-12));
  }
  EXPECT_FALSE(tool.BeginRingDrag(*editor, Area(), 700, 100));  // nowhere near a ring
  // Grab the local Z ring (bone 1's bend) and go 40° round the joint on screen.
  const std::vector<RingOnScreen> on_screen = tool.RingsOnScreen(*editor, Area());
  ASSERT_TRUE(on_screen[2].grabbable);
  const double x0 = on_screen[2].grab_x, y0 = on_screen[2].grab_y;
  ASSERT_TRUE(tool.BeginRingDrag(*editor, Area(), x0, y0));
  EXPECT_TRUE(tool.active());
  EXPECT_FALSE(tool.modal());
  EXPECT_TRUE(tool.IdleRings(*editor, Area()).empty());
  const double start = std::atan2(300 - y0, x0 - 400) / kDeg;
  const double r = std::hypot(x0 - 400, y0 - 300);
  for (int step = 1; step <= 4; ++step) {
    RotateInput input = MouseAt(start + 10 * step, r);
    input.left_down = true;
    tool.Update(*editor, Area(), input);
  }
  const double facing = frame.col(2).dot(Camera().Eye() - Vec3(1, 0, 0)) >= 0 ? 1 : -1;
  EXPECT_NEAR(tool.degrees(), facing * 40, 1e-9);
  EXPECT_EQ(tool.axis_name(), "local Z");
  EXPECT_TRUE(
      kinematics::EulerAnglesToRotation(editor->CurrentPose()[1])
          .isApprox(kinematics::EulerAnglesToRotation(kPosed) * kinematics::RotationZ(facing * 40),
                    1e-12));
  tool.Update(*editor, Area(), MouseAt(start + 40, r));  // released
  EXPECT_FALSE(tool.active());
  EXPECT_EQ(editor->history().Labels(), std::vector<std::string>{"Rotate bone_1"});
  ASSERT_TRUE(editor->Undo());
  EXPECT_EQ(editor->CurrentPose(), before);
}

TEST(RotateTool, NothingToRotateWithoutAnActiveBoneOrDuringAnotherDrag) {
  std::unique_ptr<edit::Editor> editor = ArmEditor();
  RotateTool tool;
  editor->selection().bones.clear();
  EXPECT_FALSE(tool.BeginModal(*editor, 500, 300));
  EXPECT_TRUE(tool.IdleRings(*editor, Area()).empty());
  editor->selection().bones = {1};
  editor->BeginRotate(1);
  EXPECT_FALSE(tool.BeginModal(*editor, 500, 300));
  EXPECT_TRUE(tool.IdleRings(*editor, Area()).empty());
  editor->CancelDrag();
}

}  // namespace
}  // namespace marionette::app
