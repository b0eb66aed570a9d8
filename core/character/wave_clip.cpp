#include "core/character/wave_clip.h"

#include <algorithm>
#include <cassert>
#include <numbers>
#include <string>
#include <vector>

#include "core/base/angles.h"
#include "core/kinematics/rotation_to_euler_angles.h"

namespace marionette::character {
namespace {

// Key times, seconds: rise, three sways, down.
const std::vector<double> kTimes = {0.0, 0.6, 1.0, 1.4, 1.8, 2.2, 3.0};
// How far the right upper arm is raised above horizontal at each key (degrees); the first and
// last keys are the rest pose.
const std::vector<double> kRaise = {0, 15, 0, 30, 0, 25, 0};

// xzx of a bone whose ancestors are at rest, for a rotation `world` about its tail in rest space.
Vec3 AnglesForRestSpaceRotation(const rig::Bone& bone, const Mat3& world, const Vec3& reference) {
  const Mat3 frame = bone.rest_T.linear();
  return kinematics::RotationToEulerAngles(frame.transpose() * world * frame, reference);
}

// The right upper arm: twisted a quarter turn so the elbow bends upwards, then raised in the
// frontal plane (about +z) from 40° below horizontal to `raise` degrees above it.
Vec3 RightUpperArm(const rig::Bone& bone, double raise, const Vec3& reference) {
  const Vec3 axis = bone.rest_T.linear().col(0);
  const Mat3 twist = Eigen::AngleAxisd(Radians(90), axis).toRotationMatrix();
  const Mat3 lift =
      Eigen::AngleAxisd(-(40 + raise) * kRadiansPerDegree, Vec3::UnitZ()).toRotationMatrix();
  return AnglesForRestSpaceRotation(bone, lift * twist, reference);
}

animation::Track MakeTrack(const rig::Skeleton& skeleton, const std::string& name,
                           const std::vector<Vec3>& angles) {
  animation::Track track;
  track.bone = skeleton.FindBone(name);
  assert(track.bone >= 0 && angles.size() == kTimes.size());
  for (size_t k = 0; k < kTimes.size(); ++k) track.keys.push_back({kTimes[k], angles[k]});
  return track;
}

std::vector<Vec3> RightUpperArmKeys(const rig::Bone& bone) {
  std::vector<Vec3> angles;
  Vec3 previous = Vec3::Zero();
  for (size_t k = 0; k < kTimes.size(); ++k) {
    const bool rest = k == 0 || k + 1 == kTimes.size();
    angles.push_back(rest ? Vec3::Zero() : RightUpperArm(bone, kRaise[k], previous));
    previous = angles.back();
  }
  return angles;
}

}  // namespace

animation::Clip WaveClip(const rig::Skeleton& skeleton) {
  animation::Clip clip;
  clip.name = "wave";
  const int upper_arm = skeleton.FindBone("upper_arm.R");
  assert(upper_arm >= 0);
  const Vec3 zero = Vec3::Zero();
  clip.tracks.push_back(
      MakeTrack(skeleton, "spine.003",
                {zero, {0, 4, -6}, {0, 5, -8}, {0, 4, -8}, {0, 5, -8}, {0, 4, -6}, zero}));
  clip.tracks.push_back(
      MakeTrack(skeleton, "head",
                {zero, {-15, 6, 0}, {-18, 8, 0}, {-15, 4, 0}, {-18, 8, 0}, {-12, 5, 0}, zero}));
  clip.tracks.push_back(
      MakeTrack(skeleton, "upper_arm.R", RightUpperArmKeys(skeleton.bone(upper_arm))));
  clip.tracks.push_back(
      MakeTrack(skeleton, "forearm.R",
                {zero, {0, 100, 0}, {0, 105, 0}, {0, 100, 0}, {0, 105, 0}, {0, 100, 0}, zero}));
  clip.tracks.push_back(
      MakeTrack(skeleton, "hand.R",
                {zero, {0, 10, 0}, {0, -25, 0}, {0, 30, 0}, {0, -25, 0}, {0, 20, 0}, zero}));
  clip.tracks.push_back(
      MakeTrack(skeleton, "upper_arm.L",
                {zero, {0, 8, 0}, {0, 10, 0}, {0, 8, 0}, {0, 10, 0}, {0, 8, 0}, zero}));
  // In skeleton order, as a keyframe file stores them.
  std::sort(clip.tracks.begin(), clip.tracks.end(),
            [](const animation::Track& a, const animation::Track& b) { return a.bone < b.bone; });
  return clip;
}

}  // namespace marionette::character
