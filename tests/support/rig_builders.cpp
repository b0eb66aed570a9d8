#include "tests/support/rig_builders.h"

#include <cassert>
#include <numbers>
#include <string>
#include <vector>

#include "core/rig/make_bone.h"

namespace marionette::testing {

rig::Bone MakeBone(int parent, const Vec3& tail, double length, const Mat3& rotation) {
  rig::Bone bone;
  bone.parent = parent;
  bone.rest_T = Affine::Identity();
  bone.rest_T.linear() = rotation;
  bone.rest_T.translation() = tail;
  bone.length = length;
  bone.xzx_min = Vec3::Constant(-180);
  bone.xzx_max = Vec3::Constant(180);
  return bone;
}

Affine RigidTransform(const Vec3& axis, double degrees, const Vec3& translation) {
  Affine t = Affine::Identity();
  t.linear() =
      Eigen::AngleAxisd(degrees * std::numbers::pi / 180, axis.normalized()).toRotationMatrix();
  t.translation() = translation;
  return t;
}

Affine RotationAbout(const Vec3& axis, double degrees, const Vec3& pivot) {
  return Eigen::Translation3d(pivot) * RigidTransform(axis, degrees, Vec3::Zero()) *
         Eigen::Translation3d(-pivot);
}

rig::Skeleton MakeChain(int count, double length, double limit_degrees) {
  std::vector<rig::Bone> bones;
  for (int i = 0; i < count; ++i) {
    bones.push_back(MakeBone(i - 1, Vec3(i * length, 0, 0), length));
    bones.back().xzx_min = Vec3::Constant(-limit_degrees);
    bones.back().xzx_max = Vec3::Constant(limit_degrees);
  }
  Result<rig::Skeleton> skeleton = rig::Skeleton::Create(std::move(bones), "chain");
  assert(skeleton.ok());
  return std::move(skeleton).value();
}

rig::Rig MakeChainRig(int count, double length) {
  rig::Rig rig;
  rig.name = "chain";
  rig.skeleton = MakeChain(count, length);
  return rig;
}

rig::Skeleton MakeTPoseHumanoid() {
  const Vec3 up = Vec3::UnitY(), forward = Vec3::UnitZ(), back = -Vec3::UnitZ();
  std::vector<rig::Bone> b;
  auto add = [&b](const std::string& name, int parent, const Vec3& tail, const Vec3& tip,
                  const Vec3& bend, const Vec3& lower, const Vec3& upper) {
    rig::Bone bone = rig::MakeBone(name, parent, tail, tip, bend);
    bone.xzx_min = lower;
    bone.xzx_max = upper;
    b.push_back(bone);
    return static_cast<int>(b.size()) - 1;
  };
  const int hips =
      add("hips", -1, {0, 0.95, 0}, {0, 1.05, 0}, forward, {-30, -20, -30}, {30, 20, 30});
  int spine = hips;
  for (int k = 0; k < 3; ++k) {
    const double y = 1.05 + 0.12 * k;
    spine = add("spine_" + std::to_string(k + 1), spine, {0, y, 0}, {0, y + 0.12, 0}, forward,
                {-10, -15, -10}, {10, 30, 10});
  }
  const int neck =
      add("neck", spine, {0, 1.41, 0}, {0, 1.51, 0}, forward, {-20, -30, -20}, {20, 40, 20});
  add("head", neck, {0, 1.51, 0}, {0, 1.71, 0}, forward, {-30, -30, -30}, {30, 30, 30});
  for (const double side : {1.0, -1.0}) {
    const std::string s = side > 0 ? "_l" : "_r";
    const int clavicle = add("clavicle" + s, spine, {0.02 * side, 1.38, 0}, {0.18 * side, 1.40, 0},
                             up, {-10, -10, 0}, {10, 30, 0});
    const int upper_arm = add("upper_arm" + s, clavicle, {0.18 * side, 1.40, 0},
                              {0.46 * side, 1.40, 0}, forward, {-90, -100, -90}, {90, 100, 90});
    const int forearm = add("forearm" + s, upper_arm, {0.46 * side, 1.40, 0},
                            {0.72 * side, 1.40, 0}, forward, {0, 0, -45}, {0, 150, 45});
    add("hand" + s, forearm, {0.72 * side, 1.40, 0}, {0.90 * side, 1.40, 0}, forward, {0, -70, -25},
        {0, 80, 25});
    const int thigh = add("thigh" + s, hips, {0.09 * side, 0.95, 0}, {0.09 * side, 0.52, 0},
                          forward, {-40, -30, -40}, {40, 110, 40});
    const int shin = add("shin" + s, thigh, {0.09 * side, 0.52, 0}, {0.09 * side, 0.10, 0}, back,
                         {0, 0, 0}, {0, 150, 0});
    const int foot = add("foot" + s, shin, {0.09 * side, 0.10, 0}, {0.09 * side, 0.02, 0.14}, up,
                         {0, -45, -20}, {0, 30, 20});
    add("toes" + s, foot, {0.09 * side, 0.02, 0.14}, {0.09 * side, 0.02, 0.20}, up, {0, -30, 0},
        {0, 60, 0});
  }
  Result<rig::Skeleton> skeleton = rig::Skeleton::Create(std::move(b), "humanoid");
  assert(skeleton.ok());
  return std::move(skeleton).value();
}

}  // namespace marionette::testing
