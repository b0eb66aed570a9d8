#include "core/animation/lossless_angle_track.h"

#include "core/animation/sample_track.h"
#include "core/kinematics/euler_angles_to_transform.h"
#include "core/kinematics/rotation_to_euler_angles.h"

namespace marionette::animation {
namespace {

constexpr int kChecksPerSegment = 16;
constexpr double kTolerance = 1e-9;

Quat ToQuat(const Vec4& xyzw) { return Quat(xyzw[3], xyzw[0], xyzw[1], xyzw[2]).normalized(); }

// The angle keys, or nothing when an interpolation has no angle counterpart.
std::optional<Track> AngleKeys(const Track& track) {
  Track angles{track.bone, {}, false};
  Vec3 previous = Vec3::Zero();
  for (const Key& key : track.keys) {
    if (key.interpolation == Interpolation::kCubicSpline) return std::nullopt;
    Key angle_key;
    angle_key.time = key.time;
    angle_key.interpolation =
        key.interpolation == Interpolation::kStep ? Interpolation::kStep : Interpolation::kLinear;
    angle_key.xzx =
        kinematics::RotationToEulerAngles(ToQuat(key.rotation).toRotationMatrix(), previous);
    previous = angle_key.xzx;
    angles.keys.push_back(angle_key);
  }
  return angles;
}

bool SameAt(const Track& quaternion, const Track& angles, double t) {
  const Mat3 expected = SampleTrackRotation(quaternion, t).toRotationMatrix();
  const Mat3 actual = kinematics::EulerAnglesToRotation(SampleTrack(angles, t));
  return (expected - actual).cwiseAbs().maxCoeff() <= kTolerance;
}

}  // namespace

std::optional<Track> LosslessAngleTrack(const Track& track) {
  if (!track.quaternion) return track;
  std::optional<Track> angles = AngleKeys(track);
  if (!angles) return std::nullopt;
  const std::vector<Key>& keys = track.keys;
  for (size_t k = 0; k < keys.size(); ++k) {
    if (!SameAt(track, *angles, keys[k].time)) return std::nullopt;
    if (k + 1 == keys.size()) break;
    for (int i = 1; i < kChecksPerSegment; ++i) {
      const double t = keys[k].time + (keys[k + 1].time - keys[k].time) * i / kChecksPerSegment;
      if (!SameAt(track, *angles, t)) return std::nullopt;
    }
  }
  return angles;
}

}  // namespace marionette::animation
