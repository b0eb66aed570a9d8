#include "core/view/orbit_camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace marionette::view {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kWidth = 800.0;
constexpr double kHeight = 600.0;

// Focal length in pixels of the default 35° vertical field of view in a kHeight-high viewport.
double FocalPixels() { return 0.5 * kHeight / std::tan(17.5 * kDeg); }

Vec3 ToCamera(const OrbitCamera& camera, const Vec3& p) {
  return (camera.View() * p.homogeneous()).head<3>();
}

// Camera depth of p: its distance from the eye along the viewing direction.
double Depth(const OrbitCamera& camera, const Vec3& p) {
  return camera.Forward().dot(p - camera.Eye());
}

Eigen::Vector2d Screen(const OrbitCamera& camera, const Vec3& p) {
  const std::optional<Eigen::Vector3d> s = camera.WorldToScreen(p, kWidth, kHeight);
  EXPECT_TRUE(s.has_value());
  return s ? Eigen::Vector2d(s->head<2>()) : Eigen::Vector2d::Constant(NAN);
}

TEST(OrbitCamera, DefaultsAndClamps) {
  OrbitCamera camera;
  EXPECT_EQ(camera.target(), Vec3::Zero());
  EXPECT_EQ(camera.distance(), 5.0);
  EXPECT_EQ(camera.fov_y_degrees(), 35.0);
  camera.SetAngles(370.0, 120.0);
  EXPECT_NEAR(camera.yaw_degrees(), 10.0, 1e-12);
  EXPECT_EQ(camera.pitch_degrees(), 89.0);
  camera.SetAngles(-190.0, -95.0);
  EXPECT_NEAR(camera.yaw_degrees(), 170.0, 1e-12);
  EXPECT_EQ(camera.pitch_degrees(), -89.0);
  camera.SetDistance(0.0);
  EXPECT_EQ(camera.distance(), 1e-3);
  camera.SetDistance(1e9);
  EXPECT_EQ(camera.distance(), 1e4);
}

TEST(OrbitCamera, EyeAndViewAtZeroAngles) {
  const OrbitCamera camera(Vec3(1, 2, 3), 4.0, 0.0, 0.0);
  EXPECT_TRUE(camera.Eye().isApprox(Vec3(1, 2, 7), 1e-15));
  EXPECT_TRUE(camera.Forward().isApprox(Vec3(0, 0, -1), 1e-15));
  EXPECT_TRUE(camera.Orientation().isIdentity(1e-15));
  EXPECT_TRUE(ToCamera(camera, Vec3(1, 2, 3)).isApprox(Vec3(0, 0, -4), 1e-15));
  EXPECT_NEAR(ToCamera(camera, camera.Eye()).norm(), 0.0, 1e-15);
  // World +x is the image's right, +y its up.
  EXPECT_TRUE(ToCamera(camera, Vec3(2, 2, 3)).isApprox(Vec3(1, 0, -4), 1e-15));
  EXPECT_TRUE(ToCamera(camera, Vec3(1, 3, 3)).isApprox(Vec3(0, 1, -4), 1e-15));
  EXPECT_TRUE(camera.View().row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1)));
}

TEST(OrbitCamera, EyeFromYawAndPitchByHand) {
  // yaw 90: the camera sits on +x looking towards −x; pitch 30 lifts it by d sin 30.
  const OrbitCamera side(Vec3::Zero(), 2.0, 90.0, 0.0);
  EXPECT_TRUE(side.Eye().isApprox(Vec3(2, 0, 0), 1e-15));
  const OrbitCamera above(Vec3::Zero(), 2.0, 0.0, 30.0);
  EXPECT_NEAR((above.Eye() - Vec3(0, 1, std::sqrt(3.0))).norm(), 0.0, 1e-15);
  // Positive pitch looks down at the target.
  EXPECT_LT(above.Forward().y(), 0.0);
  const OrbitCamera both(Vec3(1, 0, 0), 2.0, -30.0, 60.0);
  // (sin yaw cos pitch, sin pitch, cos yaw cos pitch) = (−½·½, √3/2, √3/2·½).
  const Vec3 expected = Vec3(1, 0, 0) + 2.0 * Vec3(-0.25, std::sqrt(3.0) / 2, std::sqrt(3.0) / 4);
  EXPECT_NEAR((both.Eye() - expected).norm(), 0.0, 1e-14);
  EXPECT_TRUE(ToCamera(both, both.target()).isApprox(Vec3(0, 0, -2), 1e-14));
}

TEST(OrbitCamera, OrientationIsARightHandedFrameWithoutRoll) {
  const OrbitCamera camera(Vec3(0.3, -1, 2), 3.0, 123.0, -41.0);
  const Mat3 r = camera.Orientation();
  EXPECT_TRUE((r.transpose() * r).isIdentity(1e-14));
  EXPECT_NEAR(r.determinant(), 1.0, 1e-14);
  EXPECT_NEAR(r.col(0).y(), 0.0, 1e-15);  // the right axis stays horizontal
  EXPECT_GT(r.col(1).y(), 0.0);           // and the up axis points up
  const Mat3 world_to_camera = camera.View().topLeftCorner<3, 3>();
  EXPECT_TRUE(world_to_camera.isApprox(r.transpose(), 1e-15));
}

TEST(OrbitCamera, ProjectionEntriesByHand) {
  const OrbitCamera camera(Vec3::Zero(), 2.0, 0.0, 0.0);
  EXPECT_DOUBLE_EQ(camera.Near(), 0.02);
  EXPECT_DOUBLE_EQ(camera.Far(), 200.0);
  EXPECT_LE(camera.Far() / camera.Near(), 1e4 * (1 + 1e-12));
  const Eigen::Matrix4d p = camera.Projection(2.0);
  const double f = 1.0 / std::tan(17.5 * kDeg);
  EXPECT_NEAR(p(0, 0), f / 2.0, 1e-14);
  EXPECT_NEAR(p(1, 1), f, 1e-14);
  EXPECT_NEAR(p(2, 2), -200.02 / 199.98, 1e-14);
  EXPECT_NEAR(p(2, 3), -2.0 * 200.0 * 0.02 / 199.98, 1e-14);
  EXPECT_EQ(p(3, 2), -1.0);
  EXPECT_EQ(p(3, 3), 0.0);
  // Depth −1 on the near plane, +1 on the far plane.
  for (const auto& [z, ndc] : {std::pair{-0.02, -1.0}, std::pair{-200.0, 1.0}}) {
    const Eigen::Vector4d clip = p * Eigen::Vector4d(0, 0, z, 1);
    EXPECT_NEAR(clip.z() / clip.w(), ndc, 1e-12);
  }
}

TEST(OrbitCamera, WorldToScreenByHand) {
  const OrbitCamera camera(Vec3(1, 2, 3), 4.0, 0.0, 0.0);
  const std::optional<Eigen::Vector3d> centre =
      camera.WorldToScreen(Vec3(1, 2, 3), kWidth, kHeight);
  ASSERT_TRUE(centre.has_value());
  EXPECT_NEAR(centre->x(), 400.0, 1e-12);
  EXPECT_NEAR(centre->y(), 300.0, 1e-12);
  // Depth 4 with near 0.04, far 400: (f + n) / (f − n) − 2 f n / ((f − n) · 4).
  EXPECT_NEAR(centre->z(), (400.04 - 2 * 400 * 0.04 / 4) / 399.96, 1e-14);
  // Half a screen height up at the target's depth is the top edge; a quarter width right is x =
  // 600.
  const double half_height = 4.0 * std::tan(17.5 * kDeg);
  EXPECT_TRUE(Screen(camera, Vec3(1, 2 + half_height, 3)).isApprox(Eigen::Vector2d(400, 0), 1e-12));
  const double half_width = half_height * kWidth / kHeight;
  EXPECT_TRUE(
      Screen(camera, Vec3(1 + 0.5 * half_width, 2, 3)).isApprox(Eigen::Vector2d(600, 300), 1e-12));
  // y grows downwards: a point below the target is below the centre.
  EXPECT_GT(Screen(camera, Vec3(1, 1.5, 3)).y(), 300.0);
}

TEST(OrbitCamera, WorldToScreenRejectsPointsBehindTheCamera) {
  const OrbitCamera camera(Vec3::Zero(), 4.0, 0.0, 0.0);  // eye at (0, 0, 4)
  EXPECT_FALSE(camera.WorldToScreen(Vec3(0, 0, 5), kWidth, kHeight).has_value());
  EXPECT_FALSE(camera.WorldToScreen(Vec3(0.3, -0.2, 4), kWidth, kHeight).has_value());
  EXPECT_TRUE(camera.WorldToScreen(Vec3(0, 0, 3.99), kWidth, kHeight).has_value());
}

TEST(OrbitCamera, ScreenRayThroughTheCentreHitsTheTarget) {
  const OrbitCamera camera(Vec3(0.5, 1, -2), 3.0, 47.0, 22.0);
  const Ray ray = camera.ScreenRay(400, 300, kWidth, kHeight);
  EXPECT_TRUE(ray.origin.isApprox(camera.Eye(), 1e-15));
  EXPECT_NEAR(ray.direction.norm(), 1.0, 1e-15);
  EXPECT_NEAR((ray.At(3.0) - camera.target()).norm(), 0.0, 1e-14);
}

TEST(OrbitCamera, ScreenRayThroughTheTopLeftCornerByHand) {
  const OrbitCamera camera(Vec3::Zero(), 4.0, 0.0, 0.0);
  const Ray ray = camera.ScreenRay(0, 0, kWidth, kHeight);
  const double t = std::tan(17.5 * kDeg);
  const Vec3 expected = Vec3(-t * kWidth / kHeight, t, -1).normalized();
  EXPECT_TRUE(ray.direction.isApprox(expected, 1e-15));
}

TEST(OrbitCamera, WorldToScreenInvertsScreenRayAtRandomPixels) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const OrbitCamera camera(Vec3(unit(rng), unit(rng), unit(rng)), 0.5 + 5 * unit(rng),
                             360 * unit(rng) - 180, 170 * unit(rng) - 85);
    const double width = 200 + 1000 * unit(rng), height = 200 + 800 * unit(rng);
    const double x = width * unit(rng), y = height * unit(rng);
    const Ray ray = camera.ScreenRay(x, y, width, height);
    const std::optional<Eigen::Vector3d> s =
        camera.WorldToScreen(ray.At(camera.distance() * (0.1 + 2 * unit(rng))), width, height);
    ASSERT_TRUE(s.has_value());
    EXPECT_NEAR(s->x(), x, 1e-9) << i;
    EXPECT_NEAR(s->y(), y, 1e-9) << i;
    EXPECT_GT(s->z(), -1.0);
    EXPECT_LT(s->z(), 1.0);
  }
}

TEST(OrbitCamera, OrbitRightByAHundredPixelsTurnsYawBackThirtyDegrees) {
  OrbitCamera camera(Vec3(1, 2, 3), 2.0, 0.0, 0.0);
  camera.Orbit(100.0, 0.0);
  EXPECT_NEAR(camera.yaw_degrees(), -30.0, 1e-12);
  EXPECT_NEAR((camera.Eye() - Vec3(0, 2, 3 + std::sqrt(3.0))).norm(), 0.0, 1e-14);
  // The scene follows the mouse: a point between the target and the old eye now shows right of
  // the centre.
  EXPECT_GT(Screen(camera, Vec3(1, 2, 3.5)).x(), 400.0 + 1.0);
}

TEST(OrbitCamera, OrbitDownRaisesTheCameraAndClampsThePitch) {
  OrbitCamera camera(Vec3(1, 2, 3), 2.0, 0.0, 0.0);
  camera.Orbit(0.0, 100.0);
  EXPECT_NEAR(camera.pitch_degrees(), 30.0, 1e-12);
  EXPECT_NEAR((camera.Eye() - Vec3(1, 3, 3 + std::sqrt(3.0))).norm(), 0.0, 1e-14);
  // The near side tilts down with the mouse.
  EXPECT_GT(Screen(camera, Vec3(1, 2, 3.5)).y(), 300.0 + 1.0);
  camera.Orbit(0.0, 1000.0);
  EXPECT_EQ(camera.pitch_degrees(), 89.0);
  camera.Orbit(0.0, -10000.0);
  EXPECT_EQ(camera.pitch_degrees(), -89.0);
}

TEST(OrbitCamera, PanKeepsPointsAtTheTargetDepthUnderTheCursor) {
  OrbitCamera camera(Vec3(0.2, 1.1, -0.4), 3.0, 35.0, 20.0);
  const Vec3 old_target = camera.target();
  // Another point at the target's depth, off-centre.
  const Vec3 beside =
      old_target + 0.4 * camera.Orientation().col(0) - 0.3 * camera.Orientation().col(1);
  const Eigen::Vector2d beside_before = Screen(camera, beside);
  const Vec3 old_forward = camera.Forward();
  camera.Pan(37.0, -21.0, kHeight);
  EXPECT_TRUE(Screen(camera, old_target).isApprox(Eigen::Vector2d(437, 279), 1e-9));
  EXPECT_TRUE(Screen(camera, beside).isApprox(beside_before + Eigen::Vector2d(37, -21), 1e-9));
  EXPECT_TRUE(Screen(camera, camera.target()).isApprox(Eigen::Vector2d(400, 300), 1e-9));
  // The view only translates, parallel to the image plane.
  EXPECT_TRUE(camera.Forward().isApprox(old_forward, 1e-15));
  EXPECT_NEAR(old_forward.dot(camera.target() - old_target), 0.0, 1e-15);
  // 37 px at depth 3 is 37 · 2 · 3 tan 17.5° / 600 m.
  const double metres = std::hypot(37.0, 21.0) * 2 * 3 * std::tan(17.5 * kDeg) / kHeight;
  EXPECT_NEAR((camera.target() - old_target).norm(), metres, 1e-14);
}

TEST(OrbitCamera, ZoomScalesTheDistance) {
  OrbitCamera camera(Vec3::Zero(), 2.0, 10.0, 10.0);
  camera.Zoom(1.0);
  EXPECT_NEAR(camera.distance(), 1.7, 1e-15);
  camera.Zoom(-2.0);
  EXPECT_NEAR(camera.distance(), 2.0 / 0.85, 1e-14);
  camera.Zoom(1000.0);
  EXPECT_EQ(camera.distance(), 1e-3);
  camera.Zoom(-1000.0);
  EXPECT_EQ(camera.distance(), 1e4);
  EXPECT_EQ(camera.target(), Vec3::Zero());
}

// max(|NDC x|, |NDC y|) of the box corners, all of which must be visible.
double LargestNdcOfCorners(const OrbitCamera& camera, const Vec3& lo, const Vec3& hi, double width,
                           double height) {
  double largest = 0.0;
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 p((corner & 1) ? hi.x() : lo.x(), (corner & 2) ? hi.y() : lo.y(),
                 (corner & 4) ? hi.z() : lo.z());
    const std::optional<Eigen::Vector3d> s = camera.WorldToScreen(p, width, height);
    EXPECT_TRUE(s.has_value());
    if (!s) continue;
    EXPECT_GE(s->x(), 0.0);
    EXPECT_LE(s->x(), width);
    EXPECT_GE(s->y(), 0.0);
    EXPECT_LE(s->y(), height);
    EXPECT_GT(s->z(), -1.0);
    EXPECT_LT(s->z(), 1.0);
    largest =
        std::max({largest, std::abs(2 * s->x() / width - 1), std::abs(2 * s->y() / height - 1)});
  }
  return largest;
}

TEST(OrbitCamera, FrameFitsTheBoundingSphereInTheVerticalFieldOfView) {
  // A standing figure's box in a landscape viewport: the vertical field of view is the tighter.
  const Vec3 lo(-0.2, 0.0, -0.15), hi(0.2, 1.8, 0.15);
  OrbitCamera camera(Vec3(5, 5, 5), 100.0, 0.0, 0.0);
  camera.Frame(lo, hi, 16.0 / 9.0);
  EXPECT_TRUE(camera.target().isApprox(Vec3(0, 0.9, 0), 1e-15));
  const double radius = 0.5 * std::sqrt(0.16 + 3.24 + 0.09);
  EXPECT_NEAR(camera.distance(), radius / std::sin(17.5 * kDeg), 1e-12);
  EXPECT_EQ(camera.yaw_degrees(), 0.0);
  // The top corners nearest the camera: y = 0.9 / ((d − 0.15) tan 17.5°) ≈ 0.966 in NDC.
  EXPECT_GT(LargestNdcOfCorners(camera, lo, hi, 1600, 900), 0.95);
}

TEST(OrbitCamera, FrameUsesTheHorizontalFieldOfViewInAPortraitViewport) {
  const Vec3 lo(-1, -0.1, -0.1), hi(1, 0.1, 0.1);
  OrbitCamera camera(Vec3::Zero(), 1.0, 30.0, 25.0);
  camera.Frame(lo, hi, 0.5);
  const double half_horizontal = std::atan(0.5 * std::tan(17.5 * kDeg));
  EXPECT_NEAR(camera.distance(), std::sqrt(1.02) / std::sin(half_horizontal), 1e-12);
  EXPECT_NEAR(camera.yaw_degrees(), 30.0, 1e-12);
  EXPECT_NEAR(camera.pitch_degrees(), 25.0, 1e-12);
  EXPECT_GT(LargestNdcOfCorners(camera, lo, hi, 300, 600), 0.8);
}

TEST(OrbitCamera, FrameAtAnyAngleKeepsEveryCornerInside) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 100; ++i) {
    OrbitCamera camera(Vec3::Zero(), 1.0, 360 * unit(rng) - 180, 178 * unit(rng) - 89);
    const Vec3 lo(unit(rng), unit(rng), unit(rng));
    const Vec3 hi = lo + Vec3(2 * unit(rng), 2 * unit(rng), 2 * unit(rng));
    const double width = 200 + 1000 * unit(rng), height = 200 + 1000 * unit(rng);
    camera.Frame(lo, hi, width / height);
    const double largest = LargestNdcOfCorners(camera, lo, hi, width, height);
    // The bounding sphere fills the tighter half field of view: d = r / sin(atan(min tan)).
    const double radius = 0.5 * (hi - lo).norm();
    const double tan_v = std::tan(17.5 * kDeg), tan_h = tan_v * width / height;
    const double distance = radius / std::sin(std::atan(std::min(tan_v, tan_h)));
    EXPECT_NEAR(camera.distance(), distance, 1e-12 * distance) << i;
    // And no room wasted: no corner is deeper than d + r, so the largest NDC is at least the
    // largest offset of a corner from the centre along the image's right or up axis, over that
    // axis's tan, at depth d + r. (A thin box seen end-on stays small: the least largest NDC here
    // is 0.24, so no fixed floor such as the 0.95 and 0.8 of the tests above holds at any angle.)
    const Mat3 axes = camera.Orientation();
    double offset_ndc = 0.0;
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3 p((corner & 1) ? hi.x() : lo.x(), (corner & 2) ? hi.y() : lo.y(),
                   (corner & 4) ? hi.z() : lo.z());
      const Vec3 offset = p - 0.5 * (lo + hi);
      offset_ndc = std::max({offset_ndc, std::abs(offset.dot(axes.col(0))) / tan_h,
                             std::abs(offset.dot(axes.col(1))) / tan_v});
    }
    EXPECT_GE(largest, offset_ndc / (distance + radius)) << i;
  }
}

TEST(OrbitCamera, FrameOfAPointKeepsTheDistance) {
  OrbitCamera camera(Vec3::Zero(), 2.5, 0.0, 0.0);
  camera.Frame(Vec3(1, 2, 3), Vec3(1, 2, 3), 1.0);
  EXPECT_EQ(camera.target(), Vec3(1, 2, 3));
  EXPECT_EQ(camera.distance(), 2.5);
}

TEST(OrbitCamera, DragOnViewPlaneReturnsTheAnchorAtItsOwnPixel) {
  const OrbitCamera camera(Vec3(0, 1, 0), 3.0, -20.0, 15.0);
  const Vec3 anchor(0.3, 1.4, 0.2);
  const Eigen::Vector2d pixel = Screen(camera, anchor);
  const Vec3 same = camera.DragOnViewPlane(anchor, pixel.x(), pixel.y(), kWidth, kHeight);
  EXPECT_NEAR((same - anchor).norm(), 0.0, 1e-12);
}

TEST(OrbitCamera, DragOnViewPlaneKeepsTheDepthAndLandsUnderTheCursor) {
  const OrbitCamera camera(Vec3(0, 1, 0), 3.0, -20.0, 15.0);
  const Vec3 anchor(0.3, 1.4, 0.2);
  const Vec3 moved = camera.DragOnViewPlane(anchor, 123.0, 456.0, kWidth, kHeight);
  EXPECT_NEAR(Depth(camera, moved), Depth(camera, anchor), 1e-12);
  EXPECT_TRUE(Screen(camera, moved).isApprox(Eigen::Vector2d(123, 456), 1e-9));
  // At yaw = pitch = 0 the plane is z = anchor.z and a pixel is 2 d tan 17.5° / height metres.
  const OrbitCamera front(Vec3::Zero(), 4.0, 0.0, 0.0);
  const Vec3 dragged = front.DragOnViewPlane(Vec3(0, 0, 1), 400 + 60, 300 - 30, kWidth, kHeight);
  const double metres = 2 * 3.0 * std::tan(17.5 * kDeg) / kHeight;  // depth 3
  EXPECT_TRUE(dragged.isApprox(Vec3(60 * metres, 30 * metres, 1), 1e-12));
}

TEST(OrbitCamera, DragOnViewPlaneLeavesAnAnchorBehindTheCamera) {
  const OrbitCamera camera(Vec3::Zero(), 4.0, 0.0, 0.0);
  const Vec3 behind(0.5, 0.5, 6);
  EXPECT_EQ(camera.DragOnViewPlane(behind, 10, 10, kWidth, kHeight), behind);
}

TEST(OrbitCamera, FocalLengthMatchesTheFieldOfView) {
  // One metre sideways at depth 2 is f / 2 pixels from the centre.
  const OrbitCamera camera(Vec3::Zero(), 2.0, 0.0, 0.0);
  EXPECT_NEAR(Screen(camera, Vec3(1, 0, 0)).x() - 400.0, FocalPixels() / 2.0, 1e-9);
}

}  // namespace
}  // namespace marionette::view
