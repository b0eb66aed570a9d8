#include "core/view/picking.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace marionette::view {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kWidth = 800.0;
constexpr double kHeight = 600.0;
constexpr double kRadius = 6.0;

// Eye at (0, 0, 5) looking down −z; world x, y are the image's right and up.
OrbitCamera FrontCamera() { return OrbitCamera(Vec3::Zero(), 5.0, 0.0, 0.0); }

// Focal length in pixels: a point (X, Y) at depth Z shows at (400 + F X / Z, 300 − F Y / Z).
double F() { return 0.5 * kHeight / std::tan(17.5 * kDeg); }

int PickPointAt(const std::vector<Vec3>& points, double x, double y) {
  return PickPoint(points, FrontCamera(), x, y, kWidth, kHeight, kRadius);
}

int PickSegmentAt(const std::vector<Vec3>& tails, const std::vector<Vec3>& tips, double x,
                  double y) {
  return PickSegment(tails, tips, FrontCamera(), x, y, kWidth, kHeight, kRadius);
}

TEST(PickingPoint, SelectsThePointUnderTheCursor) {
  const std::vector<Vec3> points = {Vec3(-1, 0, 0), Vec3(0.5, 0.25, 0), Vec3(0, -1, 1)};
  EXPECT_EQ(PickPointAt(points, 400 - F() / 5, 300), 0);
  EXPECT_EQ(PickPointAt(points, 400 + 0.5 * F() / 5, 300 - 0.25 * F() / 5), 1);
  EXPECT_EQ(PickPointAt(points, 400, 300 + F() / 4), 2);  // depth 4
  // Within the radius counts, just outside does not.
  EXPECT_EQ(PickPointAt(points, 400 + 5.9, 300 + F() / 4), 2);
  EXPECT_EQ(PickPointAt(points, 400 + 6.1, 300 + F() / 4), -1);
  EXPECT_EQ(PickPointAt(points, 400, 300), -1);
  EXPECT_EQ(PickPointAt({}, 400, 300), -1);
}

TEST(PickingPoint, PrefersTheNearerOfOverlappingPoints) {
  // Both show at the centre; (0, 0, 2) is 3 m from the eye, the origin 5 m.
  EXPECT_EQ(PickPointAt({Vec3(0, 0, 0), Vec3(0, 0, 2)}, 400, 300), 1);
  EXPECT_EQ(PickPointAt({Vec3(0, 0, 2), Vec3(0, 0, 0)}, 400, 300), 0);
  // A nearer point that is slightly off the cursor still wins over a farther one right on it.
  EXPECT_EQ(PickPointAt({Vec3(0, 0, 0), Vec3(0.003, 0, 2)}, 400, 300), 1);
}

TEST(PickingPoint, SkipsPointsBehindTheCameraOrBeyondTheClippingPlanes) {
  // (0, 0, 10) is 5 m behind the eye, on the viewing axis: a sign slip would show it centred.
  EXPECT_EQ(PickPointAt({Vec3(0, 0, 10)}, 400, 300), -1);
  EXPECT_EQ(PickPointAt({Vec3(0, 0, 10), Vec3(0, 0, 0)}, 400, 300), 1);
  // Nearer than the near plane (0.05 m) or farther than the far plane (500 m).
  EXPECT_EQ(PickPointAt({Vec3(0, 0, 4.97)}, 400, 300), -1);
  EXPECT_EQ(PickPointAt({Vec3(0, 0, -600)}, 400, 300), -1);
  EXPECT_EQ(PickPointAt({Vec3(0, 0, 4.9)}, 400, 300), 0);
}

TEST(PickingSegment, SelectsTheSegmentUnderTheCursor) {
  // A horizontal bone and a vertical one to its right, both at depth 5.
  const std::vector<Vec3> tails = {Vec3(-1, 0, 0), Vec3(2, -1, 0)};
  const std::vector<Vec3> tips = {Vec3(1, 0, 0), Vec3(2, 1, 0)};
  EXPECT_EQ(PickSegmentAt(tails, tips, 400 + 0.5 * F() / 5, 300 + 4), 0);
  EXPECT_EQ(PickSegmentAt(tails, tips, 400 + 2 * F() / 5 - 5, 300 - 0.7 * F() / 5), 1);
  // Beyond an end the distance is to the end point: 6.1 px past the tail misses.
  EXPECT_EQ(PickSegmentAt(tails, tips, 400 - F() / 5 - 5.9, 300), 0);
  EXPECT_EQ(PickSegmentAt(tails, tips, 400 - F() / 5 - 6.1, 300), -1);
  EXPECT_EQ(PickSegmentAt(tails, tips, 400, 300 + 20), -1);
  EXPECT_EQ(PickSegmentAt({}, {}, 400, 300), -1);
}

TEST(PickingSegment, PrefersTheNearerOfCrossingSegments) {
  // A horizontal bone at depth 5 and a vertical one at depth 4 cross at the image centre.
  const Vec3 a0(-1, 0, 0), a1(1, 0, 0), b0(0, -1, 1), b1(0, 1, 1);
  EXPECT_EQ(PickSegmentAt({a0, b0}, {a1, b1}, 400, 300), 1);
  EXPECT_EQ(PickSegmentAt({b0, a0}, {b1, a1}, 400, 300), 0);
  // Away from the crossing each is picked on its own.
  EXPECT_EQ(PickSegmentAt({a0, b0}, {a1, b1}, 400 + 50, 300), 0);
  EXPECT_EQ(PickSegmentAt({a0, b0}, {a1, b1}, 400, 300 - 50), 1);
}

TEST(PickingSegment, ComparesTheTrueDepthAtTheClosestPoint) {
  // A runs from (−1, 0, 3) (depth 2, at x = 400 − F/2) to (1, 0, −3) (depth 8, x = 400 + F/8).
  // The centre is at screen parameter s = (1/2) / (5/8) = 0.8, where A passes through the origin
  // at depth 5 (1/z interpolates: 0.2 · 1/2 + 0.8 · 1/8 = 1/5). Interpolating the depth itself
  // linearly in s would give 6.8 and lose to B, a vertical bone at depth 6.
  const Vec3 a0(-1, 0, 3), a1(1, 0, -3), b0(0, -1, -1), b1(0, 1, -1);
  EXPECT_EQ(PickSegmentAt({a0, b0}, {a1, b1}, 400, 300), 0);
  EXPECT_EQ(PickSegmentAt({b0, a0}, {b1, a1}, 400, 300), 1);
  // Moved in front of A's crossing point (depth 4.5), B wins.
  const Vec3 c0(0, -1, 0.5), c1(0, 1, 0.5);
  EXPECT_EQ(PickSegmentAt({a0, c0}, {a1, c1}, 400, 300), 1);
}

TEST(PickingSegment, ClipsTheNearPlaneInsteadOfMirroringThePartBehindTheCamera) {
  // From (1, 0, 0) (depth 5, x = 400 + F/5) through the camera plane to (1, 0, 10) (behind).
  // Clipped, its image runs from x = 400 + F/5 to the right, off screen; projecting the far
  // end naively (dividing by a negative w) would draw it through the centre.
  const std::vector<Vec3> tails = {Vec3(1, 0, 0)};
  const std::vector<Vec3> tips = {Vec3(1, 0, 10)};
  EXPECT_EQ(PickSegmentAt(tails, tips, 400, 300), -1);
  EXPECT_EQ(PickSegmentAt(tails, tips, 400 - F() / 5, 300), -1);
  EXPECT_EQ(PickSegmentAt(tails, tips, 400 + F() / 2.5, 300), 0);  // (1, 0, 2.5), depth 2.5
  // Wholly behind the camera: skipped.
  EXPECT_EQ(PickSegmentAt({Vec3(-1, 0, 6)}, {Vec3(1, 0, 6)}, 400, 300), -1);
}

TEST(PickingSegment, AZeroLengthSegmentActsAsAPoint) {
  const std::vector<Vec3> tails = {Vec3(0.5, 0, 0)};
  EXPECT_EQ(PickSegmentAt(tails, tails, 400 + 0.5 * F() / 5 + 3, 300 - 3), 0);
  EXPECT_EQ(PickSegmentAt(tails, tails, 400 + 0.5 * F() / 5 + 5, 300 - 5), -1);
}

TEST(PickingSegment, WorksFromAnOrbitedCamera) {
  const OrbitCamera camera(Vec3(0, 1, 0), 3.0, 60.0, 30.0);
  const std::vector<Vec3> tails = {Vec3(0, 0, 0), Vec3(0, 1, 0), Vec3(0, 1.5, 0)};
  const std::vector<Vec3> tips = {Vec3(0, 1, 0), Vec3(0, 1.5, 0), Vec3(0.5, 1.5, 0)};
  for (int i = 0; i < 3; ++i) {
    const Vec3 middle = 0.5 * (tails[i] + tips[i]);
    const Eigen::Vector3d s = *camera.WorldToScreen(middle, kWidth, kHeight);
    EXPECT_EQ(PickSegment(tails, tips, camera, s.x(), s.y(), kWidth, kHeight, kRadius), i);
    EXPECT_EQ(PickPoint(tips, camera, s.x(), s.y(), kWidth, kHeight, kRadius), -1);
  }
}

}  // namespace
}  // namespace marionette::view
