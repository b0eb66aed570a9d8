#include "core/view/rotation_rings.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace marionette::view {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kWidth = 800.0;
constexpr double kHeight = 600.0;

Eigen::Vector2d Screen(const OrbitCamera& camera, const Vec3& p) {
  const Eigen::Vector3d s = *camera.WorldToScreen(p, kWidth, kHeight);
  return {s.x(), s.y()};
}

// The world point at viewport pixel (x, y) whose depth along the view is `depth`.
Vec3 AtPixel(const OrbitCamera& camera, double x, double y, double depth) {
  const Ray ray = camera.ScreenRay(x, y, kWidth, kHeight);
  return ray.At(depth / ray.direction.dot(camera.Forward()));
}

TEST(RotationRings, PointsLieOnTheRingCounterClockwiseAboutItsAxis) {
  const Ring ring{Vec3(0.3, 1.2, -0.4), Vec3(1, 2, 2) / 3, 0.25};
  const std::vector<Vec3> points = RingPoints(ring, 64);
  ASSERT_EQ(points.size(), 64U);
  for (size_t k = 0; k < points.size(); ++k) {
    const Vec3 r = points[k] - ring.centre;
    EXPECT_NEAR(r.norm(), 0.25, 1e-15);
    EXPECT_NEAR(r.dot(ring.axis), 0.0, 1e-15);
    const Vec3 next = points[(k + 1) % points.size()] - ring.centre;
    // Consecutive points 360°/64 apart, turning right-handed about the axis.
    EXPECT_NEAR(std::atan2(r.cross(next).dot(ring.axis), r.dot(next)), 360.0 / 64 * kDeg, 1e-12);
  }
}

TEST(RotationRings, ARingFacingTheImagePlaneHasTheAskedRadiusOnScreen) {
  const OrbitCamera camera(Vec3(0, 1, 0), 3.0, 25.0, 10.0);
  const Vec3 centre = AtPixel(camera, 300, 250, 2.5);
  const std::array<Ring, 3> rings =
      AxisRings(centre, camera.Orientation(), 80, camera, kHeight);  // z: the camera's back axis
  const Eigen::Vector2d c = Screen(camera, centre);
  for (const Vec3& p : RingPoints(rings[2], 32)) {
    EXPECT_NEAR((Screen(camera, p) - c).norm(), 80.0, 1e-9);
  }
  for (const Ring& ring : rings) EXPECT_EQ(ring.radius, rings[2].radius);
  EXPECT_TRUE(rings[0].axis.isApprox(camera.Orientation().col(0), 1e-15));
}

TEST(RotationRings, PicksTheRingUnderTheMouseWithinTheRadius) {
  // Looking down −z at the centre: ring z is a circle of 80 px, rings x and y are seen edge-on
  // as a vertical and a horizontal line through the centre.
  const OrbitCamera camera(Vec3(0, 1, 0), 3.0, 0.0, 0.0);
  const std::array<Ring, 3> axis_rings =
      AxisRings(Vec3(0, 1, 0), Mat3::Identity(), 80, camera, kHeight);
  const std::vector<Ring> rings(axis_rings.begin(), axis_rings.end());
  const double cx = 400, cy = 300;
  auto pick = [&](double x, double y) {
    return PickRing(rings, camera, x, y, kWidth, kHeight, 6.0);
  };
  EXPECT_EQ(pick(cx + 80 * std::cos(40 * kDeg), cy - 80 * std::sin(40 * kDeg)), 2);
  EXPECT_EQ(pick(cx + 85 * std::cos(40 * kDeg), cy - 85 * std::sin(40 * kDeg)), 2);   // 5 px out
  EXPECT_EQ(pick(cx + 87 * std::cos(40 * kDeg), cy - 87 * std::sin(40 * kDeg)), -1);  // 7 px
  EXPECT_EQ(pick(cx + 74.5 * std::cos(220 * kDeg), cy - 74.5 * std::sin(220 * kDeg)), 2);
  EXPECT_EQ(pick(cx + 3, cy - 40), 0);    // the x ring: the plane x = 0, a vertical line
  EXPECT_EQ(pick(cx - 45, cy + 4), 1);    // the y ring: the plane y = 0, a horizontal line
  EXPECT_EQ(pick(cx + 40, cy - 40), -1);  // between them
  EXPECT_EQ(pick(cx + 200, cy), -1);
}

TEST(RotationRings, FrontHalvesWinOverNearerBackHalves) {
  // Looking down at a horizontal ring (axis +y): its far half is the top of the ellipse on
  // screen, and its back half. A ring parallel to the image plane (all front) passes 4 px above
  // a point 2 px above that top; the point picks the front ring, though the back half is nearer.
  const OrbitCamera camera(Vec3(0, 1, 0), 3.0, 0.0, 35.0);
  const Ring flat{Vec3(0, 1, 0), Vec3::UnitY(), 0.4};
  const Vec3 far = flat.centre - 0.4 * Vec3::UnitZ();
  ASSERT_FALSE(OnFrontHalf(flat, far, camera.Eye()));
  const Eigen::Vector2d top = Screen(camera, far);
  const Eigen::Vector2d p = top - Eigen::Vector2d(0, 2);
  const double depth = (far - camera.Eye()).dot(camera.Forward());
  const double r = 80 * camera.MetresPerPixel(depth, kHeight);
  const Ring facing{AtPixel(camera, p.x(), p.y() - 4 - 80, depth), camera.Orientation().col(2), r};
  EXPECT_EQ(PickRing({flat}, camera, p.x(), p.y(), kWidth, kHeight, 6.0), 0);
  EXPECT_EQ(PickRing({flat, facing}, camera, p.x(), p.y(), kWidth, kHeight, 6.0), 1);
  EXPECT_EQ(PickRing({facing, flat}, camera, p.x(), p.y(), kWidth, kHeight, 6.0), 0);
  // Where only the back half is within reach, it is picked.
  EXPECT_EQ(PickRing({facing, flat}, camera, top.x(), top.y() + 1, kWidth, kHeight, 3.0), 1);
}

TEST(RotationRings, GrabPointsAreOnTheirRingsFrontAndClearOfTheOthers) {
  const OrbitCamera camera(Vec3(0, 1, 0), 3.0, 35.0, 20.0);
  const Mat3 frame = Eigen::AngleAxisd(40 * kDeg, Vec3(1, 2, 0.5).normalized()).toRotationMatrix();
  const std::array<Ring, 3> axis_rings = AxisRings(Vec3(0.2, 1.1, 0), frame, 80, camera, kHeight);
  const std::vector<Ring> rings(axis_rings.begin(), axis_rings.end());
  for (int i = 0; i < 3; ++i) {
    const std::optional<Eigen::Vector2d> grab = RingGrabPoint(rings, i, camera, kWidth, kHeight);
    ASSERT_TRUE(grab.has_value());
    // On its own ring's curve, and more than the pick radius away from the others.
    EXPECT_EQ(PickRing(rings, camera, grab->x(), grab->y(), kWidth, kHeight, 6.0), i);
    EXPECT_EQ(PickRing({rings[static_cast<size_t>(i)]}, camera, grab->x(), grab->y(), kWidth,
                       kHeight, 0.5),
              0);
    for (int other = 0; other < 3; ++other) {
      if (other == i) continue;
      EXPECT_EQ(PickRing({rings[static_cast<size_t>(other)]}, camera, grab->x(), grab->y(), kWidth,
                         kHeight, 15.0),
                -1)
          << "ring " << i << " grabbed near ring " << other;
    }
  }
}

TEST(RotationRings, NothingToPickOrGrabBehindTheCamera) {
  const OrbitCamera camera(Vec3(0, 1, 0), 3.0, 0.0, 0.0);
  const std::vector<Ring> behind = {{camera.Eye() + Vec3(0, 0, 1), Vec3::UnitZ(), 0.1}};
  EXPECT_EQ(PickRing(behind, camera, 400, 300, kWidth, kHeight, 1000.0), -1);
  EXPECT_FALSE(RingGrabPoint(behind, 0, camera, kWidth, kHeight).has_value());
}

}  // namespace
}  // namespace marionette::view
