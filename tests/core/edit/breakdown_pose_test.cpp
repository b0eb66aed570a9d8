#include "core/edit/breakdown_pose.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <utility>

#include "core/base/angles.h"
#include "core/kinematics/euler_angles_to_transform.h"
#include "tests/support/matchers.h"

namespace marionette::edit {
namespace {

using animation::Clip;
using animation::Key;
using animation::Track;
using testing::IsNearPoint;

Key AngleKey(double time, const Vec3& xzx) {
  Key key;
  key.time = time;
  key.xzx = xzx;
  return key;
}

Key QuaternionKey(double time, const Quat& q) {
  Key key;
  key.time = time;
  key.rotation = Vec4(q.x(), q.y(), q.z(), q.w());
  return key;
}

Quat RotationAboutX(double degrees) {
  return Quat(Eigen::AngleAxisd(Radians(degrees), Vec3::UnitX()));
}

// A clip with one angle track on bone 0 holding `keys` (time seconds, xzx degrees).
Clip AngleClip(const std::vector<std::pair<double, Vec3>>& keys) {
  Track track;
  track.bone = 0;
  for (const auto& [time, xzx] : keys) track.keys.push_back(AngleKey(time, xzx));
  Clip clip;
  clip.tracks.push_back(track);
  return clip;
}

// Bone 0's angles after BreakdownPose at time t with factor f, from a current pose of zeros
// (or `current`).
Vec3 Breakdown(const Clip& clip, double t, double f, const Vec3& current = Vec3::Zero()) {
  const std::vector<int> bones = {0};
  std::vector<Vec3> pose;
  const std::vector<int> blended = BreakdownPose(clip, bones, t, f, {current}, &pose);
  EXPECT_EQ(blended, bones);
  return pose[0];
}

TEST(BreakdownPose, FactorZeroAndOneGiveTheKeysExactly) {
  const Vec3 previous(10, 20, 30), next(40, -50, 60);
  const Clip clip = AngleClip({{0.0, previous}, {1.0, next}});
  EXPECT_EQ(Breakdown(clip, 0.5, 0.0), previous);
  EXPECT_EQ(Breakdown(clip, 0.5, 1.0), next);
  // Just inside the ends the slerp takes over, continuously.
  EXPECT_THAT(Breakdown(clip, 0.5, 1e-10), IsNearPoint(previous, 1e-6));
  EXPECT_THAT(Breakdown(clip, 0.5, 1.0 - 1e-10), IsNearPoint(next, 1e-6));
}

TEST(BreakdownPose, HalfwayBetweenTwistKeys) {
  // Rx(0) to Rx(90) about the bone axis: halfway is Rx(45), and the linear blend (45, 0, 0).
  const Clip clip = AngleClip({{0.0, Vec3(0, 0, 0)}, {1.0, Vec3(90, 0, 0)}});
  EXPECT_THAT(Breakdown(clip, 0.5, 0.5), IsNearPoint(Vec3(45, 0, 0), 1e-9));
  // The factor does not depend on where the playhead lies between the keys.
  EXPECT_THAT(Breakdown(clip, 0.9, 0.5), IsNearPoint(Vec3(45, 0, 0), 1e-9));
  EXPECT_THAT(Breakdown(clip, 0.1, 0.25), IsNearPoint(Vec3(22.5, 0, 0), 1e-9));
}

TEST(BreakdownPose, OvershootsByHalfAndClampsTheFactor) {
  const Clip clip = AngleClip({{0.0, Vec3(0, 0, 0)}, {1.0, Vec3(90, 0, 0)}});
  EXPECT_THAT(Breakdown(clip, 0.5, 1.5), IsNearPoint(Vec3(135, 0, 0), 1e-9));
  EXPECT_THAT(Breakdown(clip, 0.5, 2.0), IsNearPoint(Vec3(135, 0, 0), 1e-9));
  EXPECT_THAT(Breakdown(clip, 0.5, -0.5), IsNearPoint(Vec3(-45, 0, 0), 1e-9));
  EXPECT_THAT(Breakdown(clip, 0.5, -3.0), IsNearPoint(Vec3(-45, 0, 0), 1e-9));
  EXPECT_EQ(ClampBreakdownFactor(2.0), 1.5);
  EXPECT_EQ(ClampBreakdownFactor(-1.0), -0.5);
  EXPECT_EQ(ClampBreakdownFactor(0.25), 0.25);
}

TEST(BreakdownPose, QuaternionKeysBlendTheShortWayRound) {
  // 10° and 350° (= −10°) about x: q(350°) has w = cos 175° < 0, so the dot with q(10°) is
  // cos 170° < 0 and the sign flips. Halfway is the identity, not Rx(180).
  Track track;
  track.bone = 0;
  track.quaternion = true;
  track.keys = {QuaternionKey(0.0, RotationAboutX(10)), QuaternionKey(1.0, RotationAboutX(350))};
  Clip clip;
  clip.tracks.push_back(track);
  EXPECT_THAT(Breakdown(clip, 0.5, 0.5), IsNearPoint(Vec3(0, 0, 0), 1e-9));
  // The keys' angles: 10 nearest the current 0, then −10 nearest 10; overshoot reaches −20.
  EXPECT_THAT(Breakdown(clip, 0.5, 0.0), IsNearPoint(Vec3(10, 0, 0), 1e-9));
  EXPECT_THAT(Breakdown(clip, 0.5, 1.0), IsNearPoint(Vec3(-10, 0, 0), 1e-9));
  EXPECT_THAT(Breakdown(clip, 0.5, 1.5), IsNearPoint(Vec3(-20, 0, 0), 1e-9));
}

TEST(BreakdownPose, QuaternionKeyAnglesFollowTheCurrentPose) {
  // Rx(170°) and Rx(−170°): the short way passes Rx(180°). Shown as 170 now, the keys read 170
  // and 190, so halfway is 180; shown as −190, they read −190 and −170, halfway −180.
  Track track;
  track.bone = 0;
  track.quaternion = true;
  track.keys = {QuaternionKey(0.0, RotationAboutX(170)), QuaternionKey(1.0, RotationAboutX(-170))};
  Clip clip;
  clip.tracks.push_back(track);
  EXPECT_THAT(Breakdown(clip, 0.5, 0.5, Vec3(170, 0, 0)), IsNearPoint(Vec3(180, 0, 0), 1e-9));
  EXPECT_THAT(Breakdown(clip, 0.5, 1.0, Vec3(170, 0, 0)), IsNearPoint(Vec3(190, 0, 0), 1e-9));
  EXPECT_THAT(Breakdown(clip, 0.5, 0.5, Vec3(-190, 0, 0)), IsNearPoint(Vec3(-180, 0, 0), 1e-9));
}

TEST(BreakdownPose, KeyAtThePlayheadIsNotANeighbour) {
  const Clip clip = AngleClip({{0.0, Vec3(0, 0, 0)}, {1.0, Vec3(50, 0, 0)}, {2.0, Vec3(90, 0, 0)}});
  // At t = 1 (and within kSameKeyTime of it) the neighbours are the keys at 0 and 2.
  EXPECT_THAT(Breakdown(clip, 1.0, 0.5), IsNearPoint(Vec3(45, 0, 0), 1e-9));
  EXPECT_THAT(Breakdown(clip, 1.0 + 1e-7, 0.5), IsNearPoint(Vec3(45, 0, 0), 1e-9));
  EXPECT_THAT(Breakdown(clip, 1.0 - 1e-7, 0.5), IsNearPoint(Vec3(45, 0, 0), 1e-9));
  // Just after it, the key at 1 is the previous one: 50 + 0.5 (90 − 50).
  EXPECT_THAT(Breakdown(clip, 1.001, 0.5), IsNearPoint(Vec3(70, 0, 0), 1e-9));
  EXPECT_THAT(Breakdown(clip, 0.999, 0.5), IsNearPoint(Vec3(25, 0, 0), 1e-9));
}

TEST(BreakdownPose, BonesWithoutBothNeighboursKeepTheCurrentPose) {
  // Bone 0: keys at 0 and 1; bone 1: no track; bone 2: keys at 0 and 2, not requested.
  Clip clip = AngleClip({{0.0, Vec3(0, 0, 0)}, {1.0, Vec3(90, 0, 0)}});
  Track other;
  other.bone = 2;
  other.keys = {AngleKey(0.0, Vec3(0, 0, 0)), AngleKey(2.0, Vec3(0, 40, 0))};
  clip.tracks.push_back(other);
  const std::vector<Vec3> current = {Vec3(7, 8, 9), Vec3(1, 2, 3), Vec3(4, 5, 6)};
  const std::vector<int> bones = {0, 1};
  std::vector<Vec3> pose;
  for (const double t : {1.5, 1.0, -1.0, 0.0}) {  // no next, key at t and no next, no previous
    EXPECT_TRUE(BreakdownPose(clip, bones, t, 0.5, current, &pose).empty()) << "t " << t;
    EXPECT_EQ(pose, current) << "t " << t;
  }
  EXPECT_EQ(BreakdownPose(clip, bones, 0.5, 0.5, current, &pose), std::vector<int>{0});
  EXPECT_THAT(pose[0], IsNearPoint(Vec3(45, 0, 0), 1e-9));
  EXPECT_EQ(pose[1], current[1]);
  EXPECT_EQ(pose[2], current[2]);
}

// q0 (1 − f) + q1 f on the unit sphere: sin((1 − f)Ω)/sin Ω q0 + sin(fΩ)/sin Ω q1, q1 on q0's
// side (Shoemake 1985); the formula extrapolates for f outside [0, 1].
Quat IndependentSlerp(Quat q0, Quat q1, double f) {
  if (q0.dot(q1) < 0) q1.coeffs() = -q1.coeffs();
  const double omega = std::acos(std::min(1.0, q0.dot(q1)));
  const Eigen::Vector4d c =
      (std::sin((1 - f) * omega) * q0.coeffs() + std::sin(f * omega) * q1.coeffs()) /
      std::sin(omega);
  return Quat(c[3], c[0], c[1], c[2]);
}

TEST(BreakdownPose, RotationIsTheSlerpOfTheKeysRotations) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> angle(-180, 180), bend(10, 170);
  for (int trial = 0; trial < 100; ++trial) {
    const Vec3 a(angle(rng), bend(rng), angle(rng)), b(angle(rng), -bend(rng), angle(rng));
    const Clip clip = AngleClip({{0.0, a}, {1.0, b}});
    const Quat q0(kinematics::EulerAnglesToRotation(a)), q1(kinematics::EulerAnglesToRotation(b));
    for (const double f : {-0.5, -0.2, 0.3, 0.5, 0.8, 1.3, 1.5}) {
      const Vec3 xzx = Breakdown(clip, 0.5, f);
      const Mat3 expected = IndependentSlerp(q0, q1, f).toRotationMatrix();
      EXPECT_LT((kinematics::EulerAnglesToRotation(xzx) - expected).cwiseAbs().maxCoeff(), 1e-9)
          << "trial " << trial << " f " << f << " xzx " << xzx.transpose();
    }
  }
}

TEST(BreakdownPose, AnglesStayContinuousWithTheKeys) {
  // 350° to 370° of twist is 20° about x; halfway is Rx(360°) = identity, shown as 360.
  EXPECT_THAT(Breakdown(AngleClip({{0.0, Vec3(350, 0, 0)}, {1.0, Vec3(370, 0, 0)}}), 0.5, 0.5),
              IsNearPoint(Vec3(360, 0, 0), 1e-9));
  // With a bend: Rz(30) Rx(350) to Rz(30) Rx(10) differ by Rx(20) on the right, so halfway is
  // Rz(30) Rx(360): (360, 30, 0).
  EXPECT_THAT(Breakdown(AngleClip({{0.0, Vec3(350, 30, 0)}, {1.0, Vec3(370, 30, 0)}}), 0.5, 0.5),
              IsNearPoint(Vec3(360, 30, 0), 1e-9));
  // On θ3: Rx(350) Rz(30) to Rx(370) Rz(30) differ by Rx(20) on the left; R_p⁻¹ R_n =
  // Rz(−30) Rx(20) Rz(30), whose half is Rz(−30) Rx(10) Rz(30), so halfway is Rx(360) Rz(30).
  EXPECT_THAT(Breakdown(AngleClip({{0.0, Vec3(0, 30, 350)}, {1.0, Vec3(0, 30, 370)}}), 0.5, 0.5),
              IsNearPoint(Vec3(0, 30, 360), 1e-9));
  // A bend beyond 180 stays beyond it: Rz(200) to Rz(220), halfway Rz(210), not Rz(−150).
  EXPECT_THAT(Breakdown(AngleClip({{0.0, Vec3(0, 200, 0)}, {1.0, Vec3(0, 220, 0)}}), 0.5, 0.5),
              IsNearPoint(Vec3(0, 210, 0), 1e-9));
}

TEST(BreakdownPose, WritesInPlace) {
  const Clip clip = AngleClip({{0.0, Vec3(0, 0, 0)}, {1.0, Vec3(90, 0, 0)}});
  std::vector<Vec3> pose = {Vec3(1, 2, 3)};
  const std::vector<int> bones = {0};
  EXPECT_EQ(BreakdownPose(clip, bones, 0.5, 0.5, pose, &pose), bones);
  EXPECT_THAT(pose[0], IsNearPoint(Vec3(45, 0, 0), 1e-9));
}

TEST(BreakdownPose, InvalidInputsBlendNothing) {
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Track zero_quaternion;
  zero_quaternion.bone = 0;
  zero_quaternion.quaternion = true;
  zero_quaternion.keys = {QuaternionKey(0.0, Quat::Identity()),
                          QuaternionKey(1.0, Quat::Identity())};
  zero_quaternion.keys[1].rotation = Vec4::Zero();
  Track infinite_quaternion = zero_quaternion;
  infinite_quaternion.keys[1].rotation = Vec4(0, 0, 0, kInf);
  struct Case {
    std::string name;
    Clip clip;
    double time;
    double factor;
  };
  const Clip good = AngleClip({{0.0, Vec3(0, 0, 0)}, {1.0, Vec3(90, 0, 0)}});
  const std::vector<Case> cases = {
      {"NaN factor", good, 0.5, kNan},
      {"NaN time", good, kNan, 0.5},
      {"zero quaternion key", Clip{"", {zero_quaternion}, {}, {}, {}}, 0.5, 0.5},
      {"infinite quaternion key", Clip{"", {infinite_quaternion}, {}, {}, {}}, 0.5, 0.5},
      {"NaN angle key", AngleClip({{0.0, Vec3(0, 0, 0)}, {1.0, Vec3(kNan, 0, 0)}}), 0.5, 0.5},
      {"NaN angle key at f = 1", AngleClip({{0.0, Vec3(0, 0, 0)}, {1.0, Vec3(0, kNan, 0)}}), 0.5,
       1.0},
  };
  const std::vector<Vec3> current = {Vec3(1, 2, 3)};
  const std::vector<int> bones = {0};
  for (const Case& c : cases) {
    std::vector<Vec3> pose;
    EXPECT_TRUE(BreakdownPose(c.clip, bones, c.time, c.factor, current, &pose).empty()) << c.name;
    EXPECT_EQ(pose, current) << c.name;
  }
}

}  // namespace
}  // namespace marionette::edit
