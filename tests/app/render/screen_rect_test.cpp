#include "app/render/screen_rect.h"

#include <gtest/gtest.h>

namespace marionette::render {
namespace {

TEST(PixelRect, UnionAndIntersection) {
  const PixelRect a{10, 20, 30, 40}, b{35, 50, 10, 20};
  EXPECT_EQ(Union(a, b), (PixelRect{10, 20, 35, 50}));
  EXPECT_EQ(Intersection(a, b), (PixelRect{35, 50, 5, 10}));
  EXPECT_TRUE(Intersection(a, PixelRect{100, 100, 5, 5}).empty());
  EXPECT_EQ(Union(PixelRect{}, b), b);
  EXPECT_EQ(Union(a, PixelRect{}), a);
}

// An orthographic projection of [-1, 1]² onto a 200 × 100 area at (10, 20): the box
// [-0.5, 0.5] × [0, 0.5] covers x 60..160 and y 70..95 (pixels), grown by the margin 2.
TEST(ProjectBox, ABoxCoversItsProjectedCornersGrownByTheMargin) {
  const PixelRect area{10, 20, 200, 100};
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-0.5, 0, -0.2), Eigen::Vector3d(0.5, 0.5, 0.3));
  const std::optional<PixelRect> rect = ProjectBox(box, Eigen::Matrix4d::Identity(), area, 2);
  ASSERT_TRUE(rect.has_value());
  EXPECT_EQ(*rect, (PixelRect{58, 68, 104, 29}));
  // Cut to the area; an empty box covers nothing.
  const Eigen::AlignedBox3d wide(Eigen::Vector3d(-3, -3, 0), Eigen::Vector3d(3, 0, 0));
  EXPECT_EQ(*ProjectBox(wide, Eigen::Matrix4d::Identity(), area, 2), (PixelRect{10, 20, 200, 52}));
  EXPECT_TRUE(ProjectBox(Eigen::AlignedBox3d(), Eigen::Matrix4d::Identity(), area, 2)->empty());
}

// A perspective camera (w = −z, looking down −z): a box in front of the eye projects; one
// reaching behind it does not.
TEST(ProjectBox, ABoxReachingBehindTheEyeHasNoRectangle) {
  Eigen::Matrix4d perspective = Eigen::Matrix4d::Zero();
  perspective(0, 0) = perspective(1, 1) = 1;
  perspective(2, 2) = -1;
  perspective(2, 3) = -0.2;
  perspective(3, 2) = -1;
  const PixelRect area{0, 0, 100, 100};
  const Eigen::AlignedBox3d front(Eigen::Vector3d(-1, -1, -4), Eigen::Vector3d(1, 1, -2));
  const std::optional<PixelRect> rect = ProjectBox(front, perspective, area, 0);
  ASSERT_TRUE(rect.has_value());
  EXPECT_EQ(*rect, (PixelRect{25, 25, 50, 50}));  // x/w in [-0.5, 0.5] at z = −2
  const Eigen::AlignedBox3d behind(Eigen::Vector3d(-1, -1, -4), Eigen::Vector3d(1, 1, 1));
  EXPECT_FALSE(ProjectBox(behind, perspective, area, 0).has_value());
}

}  // namespace
}  // namespace marionette::render
