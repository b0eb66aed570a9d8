#include "core/geometry/closed_surface_facing.h"

#include <gtest/gtest.h>

namespace marionette::geometry {
namespace {

// The unit corner tetrahedron, every face counter-clockwise seen from outside: face (0, 2, 1)
// has normal (v2 − v0) × (v1 − v0) = (0, 1, 0) × (1, 0, 0) = (0, 0, −1), out of the z = 0 side.
MatX3d Corners(const Vec3& offset = Vec3::Zero()) {
  MatX3d v(4, 3);
  v << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  return v.rowwise() + offset.transpose();
}

MatX3i Faces(int first = 0) {
  MatX3i t(4, 3);
  t << 0, 2, 1, 0, 1, 3, 1, 2, 3, 0, 3, 2;
  return t.array() + first;
}

MatX3i Flipped(MatX3i t) {
  t.col(1).swap(t.col(2));
  return t;
}

TEST(ClosedSurfaceFacing, OutwardTetrahedronIsCounterClockwise) {
  EXPECT_EQ(ClosedSurfaceFacing(Corners(), Faces()), SurfaceFacing::kCounterClockwise);
}

TEST(ClosedSurfaceFacing, InsideOutTetrahedronIsClockwise) {
  EXPECT_EQ(ClosedSurfaceFacing(Corners(), Flipped(Faces())), SurfaceFacing::kClockwise);
}

TEST(ClosedSurfaceFacing, OpenSurfaceIsUnknown) {
  EXPECT_EQ(ClosedSurfaceFacing(Corners(), Faces().topRows(3)), SurfaceFacing::kUnknown);
}

TEST(ClosedSurfaceFacing, OneFlippedFaceIsUnknown) {
  MatX3i t = Faces();
  std::swap(t(2, 1), t(2, 2));
  EXPECT_EQ(ClosedSurfaceFacing(Corners(), t), SurfaceFacing::kUnknown);
}

TEST(ClosedSurfaceFacing, PartsMustAllWindTheSameWay) {
  MatX3d v(8, 3);
  v << Corners(), Corners(Vec3(3, 0, 0));
  MatX3i same(8, 3), mixed(8, 3);
  same << Faces(), Faces(4);
  mixed << Faces(), Flipped(Faces(4));
  EXPECT_EQ(ClosedSurfaceFacing(v, same), SurfaceFacing::kCounterClockwise);
  EXPECT_EQ(ClosedSurfaceFacing(v, mixed), SurfaceFacing::kUnknown);
}

TEST(ClosedSurfaceFacing, FlatClosedSurfaceIsUnknown) {
  MatX3d v = Corners();
  v.col(2).setZero();  // the apex in the base's plane: no volume, no outside
  EXPECT_EQ(ClosedSurfaceFacing(v, Faces()), SurfaceFacing::kUnknown);
}

TEST(ClosedSurfaceFacing, FarFromTheOriginStillCounterClockwise) {
  EXPECT_EQ(ClosedSurfaceFacing(Corners(Vec3(1e4, -2e4, 5e3)), Faces()),
            SurfaceFacing::kCounterClockwise);
}

}  // namespace
}  // namespace marionette::geometry
