#include "core/edit/breakdown_pose.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <iterator>
#include <optional>

#include "core/kinematics/euler_angles_to_transform.h"
#include "core/kinematics/rotation_to_euler_angles.h"

namespace marionette::edit {
namespace {

using animation::Key;
using animation::kSameKeyTime;
using animation::Track;

// The keys on either side of t (seconds); a key within kSameKeyTime of t is neither.
struct Neighbours {
  const Key* previous = nullptr;
  const Key* next = nullptr;
};

Neighbours FindNeighbours(const std::vector<Key>& keys, double t) {
  const auto after_previous =
      std::lower_bound(keys.begin(), keys.end(), t - kSameKeyTime,
                       [](const Key& key, double time) { return key.time < time; });
  const auto next = std::upper_bound(keys.begin(), keys.end(), t + kSameKeyTime,
                                     [](double time, const Key& key) { return time < key.time; });
  Neighbours neighbours;
  if (after_previous != keys.begin()) neighbours.previous = &*std::prev(after_previous);
  if (next != keys.end()) neighbours.next = &*next;
  return neighbours;
}

// The key's rotation relative to rest (bone's canonical frame) as a unit quaternion; nothing for
// a quaternion key of zero or non-finite length.
std::optional<Quat> KeyRotation(const Track& track, const Key& key) {
  if (!track.quaternion) return Quat(kinematics::EulerAnglesToRotation(key.xzx));
  const Quat q(key.rotation[3], key.rotation[0], key.rotation[1], key.rotation[2]);
  const double length = q.norm();
  if (!(length > 0.0) || !std::isfinite(length)) return std::nullopt;
  return Quat(q.coeffs() / length);
}

// p · exp(f · log(p⁻¹ n)) for unit p, n, the shorter way round; f outside [0, 1] extrapolates.
Quat ShortestSlerp(const Quat& p, const Quat& n, double f) {
  Quat delta = p.conjugate() * n;
  if (delta.w() < 0.0) delta.coeffs() = -delta.coeffs();
  const Eigen::AngleAxisd log(delta);  // angle in [0, π]
  return p * Quat(Eigen::AngleAxisd(f * log.angle(), log.axis()));
}

// The two keys' xzx degrees for the linear blend that picks the result's representation. A
// quaternion track has none stored: the previous key's are taken nearest `current`, the next
// key's nearest the previous key's.
struct KeyAngles {
  Vec3 previous;
  Vec3 next;
};

KeyAngles AnglesOfKeys(const Track& track, const Neighbours& keys, const Quat& previous,
                       const Quat& next, const Vec3& current) {
  if (!track.quaternion) return {keys.previous->xzx, keys.next->xzx};
  const Vec3 a = kinematics::RotationToEulerAngles(previous.toRotationMatrix(), current);
  return {a, kinematics::RotationToEulerAngles(next.toRotationMatrix(), a)};
}

// The blended xzx degrees of one bone's track at time t with the clamped factor f; nothing when
// the track has no key on one side or no finite result.
std::optional<Vec3> BlendTrack(const Track& track, double t, double f, const Vec3& current) {
  const Neighbours keys = FindNeighbours(track.keys, t);
  if (keys.previous == nullptr || keys.next == nullptr) return std::nullopt;
  const std::optional<Quat> previous = KeyRotation(track, *keys.previous);
  const std::optional<Quat> next = KeyRotation(track, *keys.next);
  if (!previous || !next) return std::nullopt;
  const KeyAngles angles = AnglesOfKeys(track, keys, *previous, *next, current);
  Vec3 xzx;
  if (!track.quaternion && (f == 0.0 || f == 1.0)) {
    xzx = f == 0.0 ? angles.previous : angles.next;  // the key itself, without rounding
  } else {
    const Vec3 linear = angles.previous + f * (angles.next - angles.previous);
    const Quat blended = ShortestSlerp(*previous, *next, f);
    xzx = kinematics::RotationToEulerAngles(blended.toRotationMatrix(), linear);
  }
  if (!xzx.allFinite()) return std::nullopt;
  return xzx;
}

}  // namespace

double ClampBreakdownFactor(double factor) {
  return std::clamp(factor, kBreakdownMinFactor, kBreakdownMaxFactor);
}

std::vector<int> BreakdownPose(const animation::Clip& clip, std::span<const int> bones, double time,
                               double factor, const std::vector<Vec3>& current_pose,
                               std::vector<Vec3>* pose) {
  if (pose != &current_pose) *pose = current_pose;
  std::vector<int> blended;
  if (std::isnan(factor)) return blended;
  const double f = ClampBreakdownFactor(factor);
  const int bone_count = static_cast<int>(pose->size());
  for (const int bone : bones) {
    assert(bone >= 0 && bone < bone_count && "bone index outside current_pose");
    if (bone < 0 || bone >= bone_count) continue;
    const Track* track = clip.FindTrack(bone);
    if (track == nullptr) continue;
    Vec3& angles = (*pose)[static_cast<size_t>(bone)];
    const std::optional<Vec3> xzx = BlendTrack(*track, time, f, angles);
    if (!xzx) continue;
    angles = *xzx;
    blended.push_back(bone);
  }
  return blended;
}

}  // namespace marionette::edit
