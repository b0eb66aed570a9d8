#include "core/view/trackball.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace marionette::view {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kWidth = 800.0;
constexpr double kHeight = 600.0;

// A camera whose axes are not the world's, so world and camera axes cannot be confused.
OrbitCamera TiltedCamera() { return OrbitCamera(Vec3(0.2, 1.0, -0.3), 3.0, 40.0, 25.0); }

void ExpectRotation(const Mat3& r) {
  EXPECT_TRUE((r.transpose() * r).isIdentity(1e-12));
  EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
}

// Angle (radians) and unit axis of a rotation matrix.
Eigen::AngleAxisd AxisAngle(const Mat3& r) { return Eigen::AngleAxisd(r); }

TEST(Trackball, NoMotionIsTheIdentity) {
  const OrbitCamera camera = TiltedCamera();
  EXPECT_TRUE(TrackballRotation(430, 280, 430, 280, 400, 300, 100, camera).isIdentity(1e-15));
  EXPECT_TRUE(TrackballRotation(900, 280, 900, 280, 400, 300, 100, camera).isIdentity(1e-15));
}

TEST(Trackball, RandomDragsGiveRotations) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> pixel(0.0, 800.0);
  const OrbitCamera camera = TiltedCamera();
  for (int i = 0; i < 500; ++i) {
    ExpectRotation(
        TrackballRotation(pixel(rng), pixel(rng), pixel(rng), pixel(rng), 400, 300, 150, camera));
  }
}

TEST(Trackball, HorizontalDragTurnsAboutTheCameraUpAxisByTwiceTheArc) {
  // From the centre to x = cx + r sin 20°: the arcball points are 20° apart, the turn is 40°
  // about +up, so the side facing the viewer (camera +z) moves right (camera +x).
  const OrbitCamera camera = TiltedCamera();
  const double r = 120.0;
  const Mat3 rotation =
      TrackballRotation(400, 300, 400 + r * std::sin(20 * kDeg), 300, 400, 300, r, camera);
  ExpectRotation(rotation);
  const Eigen::AngleAxisd turn = AxisAngle(rotation);
  EXPECT_NEAR(turn.angle(), 40 * kDeg, 1e-12);
  EXPECT_TRUE(turn.axis().isApprox(camera.Orientation().col(1), 1e-12));
  const Mat3 expected =
      Eigen::AngleAxisd(40 * kDeg, camera.Orientation().col(1)).toRotationMatrix();
  EXPECT_TRUE(rotation.isApprox(expected, 1e-12));
  const Vec3 facing = rotation * camera.Orientation().col(2);
  EXPECT_GT(facing.dot(camera.Orientation().col(0)), 0.5);
}

TEST(Trackball, HorizontalDragAwayFromTheCentreStillTurnsAboutUp) {
  // A drag along the horizontal through the centre keeps both points in the x-z plane of the
  // camera: from −r sin 10° to +r sin 30° is 40° of arc, an 80° turn about up.
  const OrbitCamera camera = TiltedCamera();
  const double r = 200.0;
  const Mat3 rotation = TrackballRotation(400 - r * std::sin(10 * kDeg), 250,
                                          400 + r * std::sin(30 * kDeg), 250, 400, 250, r, camera);
  const Eigen::AngleAxisd turn = AxisAngle(rotation);
  EXPECT_NEAR(turn.angle(), 80 * kDeg, 1e-12);
  EXPECT_TRUE(turn.axis().isApprox(camera.Orientation().col(1), 1e-12));
}

TEST(Trackball, DownwardDragTurnsAboutTheCameraRightAxis) {
  // Screen y grows downwards: dragging down moves the facing side down, a positive turn about
  // the camera's right axis.
  const OrbitCamera camera = TiltedCamera();
  const double r = 100.0;
  const Mat3 rotation =
      TrackballRotation(400, 300, 400, 300 + r * std::sin(15 * kDeg), 400, 300, r, camera);
  const Eigen::AngleAxisd turn = AxisAngle(rotation);
  EXPECT_NEAR(turn.angle(), 30 * kDeg, 1e-12);
  EXPECT_TRUE(turn.axis().isApprox(camera.Orientation().col(0), 1e-12));
}

TEST(Trackball, CentreToRimIsAHalfTurnAndOutsideStaysOnTheRim) {
  const OrbitCamera camera(Vec3::Zero(), 2.0, 0.0, 0.0);  // camera axes = world axes
  const Mat3 half = TrackballRotation(400, 300, 500, 300, 400, 300, 100, camera);
  EXPECT_TRUE(half.isApprox(Vec3(-1, 1, -1).asDiagonal().toDenseMatrix(), 1e-12));
  EXPECT_TRUE(TrackballRotation(400, 300, 700, 300, 400, 300, 100, camera).isApprox(half, 1e-12));
}

TEST(Trackball, SuccessiveDragsCompose) {
  // Shoemake's doubled angle makes A -> B -> C equal A -> C (a single-angle trackball does not).
  const OrbitCamera camera = TiltedCamera();
  const double ax = 380, ay = 320, bx = 450, by = 260, cx = 360, cy = 200;
  const Mat3 ab = TrackballRotation(ax, ay, bx, by, 400, 300, 150, camera);
  const Mat3 bc = TrackballRotation(bx, by, cx, cy, 400, 300, 150, camera);
  const Mat3 ac = TrackballRotation(ax, ay, cx, cy, 400, 300, 150, camera);
  EXPECT_TRUE((bc * ab).isApprox(ac, 1e-12));
  // Dragging back undoes the turn.
  EXPECT_TRUE((TrackballRotation(bx, by, ax, ay, 400, 300, 150, camera) * ab).isIdentity(1e-12));
}

TEST(TrackballRing, QuarterTurnCounterClockwiseOnScreenIsPlusNinetyAboutAnAxisTowardsTheEye) {
  const OrbitCamera camera = TiltedCamera();
  const Vec3 pivot(0.5, 1.3, 0.1);
  const Eigen::Vector3d c = *camera.WorldToScreen(pivot, kWidth, kHeight);
  const Vec3 axis = Vec3(1, 2, 0.5).normalized();
  ASSERT_GT(axis.dot(camera.Eye() - pivot), 0.0);
  // Right of the pivot to above it (y down): counter-clockwise as seen on screen.
  const Mat3 rotation =
      RingRotation(axis, pivot, c.x() + 50, c.y(), c.x(), c.y() - 50, camera, kWidth, kHeight);
  const Mat3 expected = Eigen::AngleAxisd(90 * kDeg, axis).toRotationMatrix();
  EXPECT_TRUE(rotation.isApprox(expected, 1e-12));
  // Clockwise is −90°.
  const Mat3 back =
      RingRotation(axis, pivot, c.x() + 50, c.y(), c.x(), c.y() + 50, camera, kWidth, kHeight);
  EXPECT_TRUE(back.isApprox(expected.transpose(), 1e-12));
}

TEST(TrackballRing, AnAxisPointingAwayTurnsTheOtherWayAboutItSoTheRingFollowsTheMouse) {
  const OrbitCamera camera = TiltedCamera();
  const Vec3 pivot(0.5, 1.3, 0.1);
  const Eigen::Vector3d c = *camera.WorldToScreen(pivot, kWidth, kHeight);
  const Vec3 away = camera.Forward().cross(Vec3::UnitY()).normalized() + 2 * camera.Forward();
  ASSERT_LT(away.dot(camera.Eye() - pivot), 0.0);
  const Mat3 rotation =
      RingRotation(away, pivot, c.x() + 50, c.y(), c.x(), c.y() - 50, camera, kWidth, kHeight);
  EXPECT_TRUE(rotation.isApprox(Eigen::AngleAxisd(-90 * kDeg, away.normalized()).toRotationMatrix(),
                                1e-12));
  // The axis' length does not matter, and −axis gives the same on-screen turn.
  EXPECT_TRUE(rotation.isApprox(
      RingRotation(-3 * away, pivot, c.x() + 50, c.y(), c.x(), c.y() - 50, camera, kWidth, kHeight),
      1e-12));
}

TEST(TrackballRing, SweptAngleByHandAtTheImageCentre) {
  // The pivot is the target, at the viewport centre; the axis is the camera's back axis. The
  // mouse goes from 30° to 75° (counter-clockwise, measured with y up) around it: +45°. A point
  // on the ring then shows 45° further round.
  const OrbitCamera camera(Vec3(0, 1, 0), 3.0, -20.0, 10.0);
  const Vec3 axis = camera.Orientation().col(2);
  auto at = [](double degrees) {
    return Eigen::Vector2d(400 + 80 * std::cos(degrees * kDeg),
                           300 - 80 * std::sin(degrees * kDeg));
  };
  const Mat3 rotation = RingRotation(axis, camera.target(), at(30).x(), at(30).y(), at(75).x(),
                                     at(75).y(), camera, kWidth, kHeight);
  EXPECT_TRUE(rotation.isApprox(Eigen::AngleAxisd(45 * kDeg, axis).toRotationMatrix(), 1e-12));
  const Vec3 on_ring = camera.target() + 0.5 * camera.Orientation().col(0);  // at 0°
  const Eigen::Vector3d s = *camera.WorldToScreen(
      camera.target() + rotation * (on_ring - camera.target()), kWidth, kHeight);
  EXPECT_NEAR(std::atan2(300 - s.y(), s.x() - 400), 45 * kDeg, 1e-12);
  // Crossing the ±180° line takes the short way: from 170° to −170° is +20°.
  const Mat3 across = RingRotation(axis, camera.target(), at(170).x(), at(170).y(), at(-170).x(),
                                   at(-170).y(), camera, kWidth, kHeight);
  EXPECT_TRUE(across.isApprox(Eigen::AngleAxisd(20 * kDeg, axis).toRotationMatrix(), 1e-12));
}

TEST(TrackballRing, IdentityWhenThePivotIsBehindTheCameraOrUnderTheMouse) {
  const OrbitCamera camera(Vec3::Zero(), 3.0, 0.0, 0.0);
  EXPECT_TRUE(
      RingRotation(Vec3::UnitZ(), Vec3(0, 0, 5), 500, 300, 400, 200, camera, kWidth, kHeight)
          .isIdentity(0.0));
  EXPECT_TRUE(RingRotation(Vec3::UnitZ(), Vec3::Zero(), 400, 300, 400, 200, camera, kWidth, kHeight)
                  .isIdentity(0.0));
}

TEST(TrackballRing, SweepDegreesIsTheSignedAngleOfTheRingRotation) {
  const OrbitCamera camera = TiltedCamera();
  const Vec3 pivot(0.5, 1.3, 0.1);
  const Eigen::Vector3d c = *camera.WorldToScreen(pivot, kWidth, kHeight);
  const Vec3 towards = (camera.Eye() - pivot).normalized() + Vec3(0.2, 0, 0);
  // Right of the pivot to above it: +90° about an axis towards the eye, −90° about one away.
  EXPECT_NEAR(RingSweepDegrees(towards, pivot, c.x() + 50, c.y(), c.x(), c.y() - 50, camera, kWidth,
                               kHeight),
              90.0, 1e-12);
  EXPECT_NEAR(RingSweepDegrees(-towards, pivot, c.x() + 50, c.y(), c.x(), c.y() - 50, camera,
                               kWidth, kHeight),
              -90.0, 1e-12);
  // From (1, 0) to (1, 1) with y up, i.e. 45° counter-clockwise, then 30° clockwise from (0, 1).
  EXPECT_NEAR(RingSweepDegrees(towards, pivot, c.x() + 10, c.y(), c.x() + 10, c.y() - 10, camera,
                               kWidth, kHeight),
              45.0, 1e-12);
  const double x30 = c.x() + 20 * std::sin(30 * kDeg), y30 = c.y() - 20 * std::cos(30 * kDeg);
  EXPECT_NEAR(
      RingSweepDegrees(towards, pivot, c.x(), c.y() - 20, x30, y30, camera, kWidth, kHeight), -30.0,
      1e-12);
  // The rotation itself is the one about the axis by that angle.
  const double degrees =
      RingSweepDegrees(towards, pivot, 700, 120, 130, 410, camera, kWidth, kHeight);
  EXPECT_TRUE(
      RingRotation(towards, pivot, 700, 120, 130, 410, camera, kWidth, kHeight)
          .isApprox(Eigen::AngleAxisd(degrees * kDeg, towards.normalized()).toRotationMatrix(),
                    1e-12));
  EXPECT_EQ(RingSweepDegrees(towards, pivot, c.x(), c.y(), 10, 10, camera, kWidth, kHeight), 0.0);
}

}  // namespace
}  // namespace marionette::view
