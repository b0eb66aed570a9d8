#include "core/edit/pose_mirror.h"

#include <algorithm>
#include <array>
#include <utility>

#include "core/kinematics/euler_angles_to_transform.h"
#include "core/kinematics/rotation_to_euler_angles.h"

namespace marionette::edit {
namespace {

bool EndsWith(std::string_view s, std::string_view end) {
  return s.size() >= end.size() && s.substr(s.size() - end.size()) == end;
}
bool StartsWith(std::string_view s, std::string_view start) {
  return s.size() >= start.size() && s.substr(0, start.size()) == start;
}

Vec3 ClampToLimits(const rig::Bone& bone, const Vec3& xzx) {
  return xzx.cwiseMax(bone.xzx_min).cwiseMin(bone.xzx_max);
}

}  // namespace

std::string MirroredBoneName(std::string_view name) {
  using Pair = std::pair<std::string_view, std::string_view>;
  static constexpr std::array<Pair, 4> kSuffixes = {Pair{".L", ".R"}, Pair{"_L", "_R"},
                                                    Pair{".l", ".r"}, Pair{"_l", "_r"}};
  for (const auto& [a, b] : kSuffixes) {
    if (EndsWith(name, a))
      return std::string(name.substr(0, name.size() - a.size())) + std::string(b);
    if (EndsWith(name, b))
      return std::string(name.substr(0, name.size() - b.size())) + std::string(a);
  }
  static constexpr std::array<Pair, 2> kPrefixes = {Pair{"l_", "r_"}, Pair{"L_", "R_"}};
  for (const auto& [a, b] : kPrefixes) {
    if (StartsWith(name, a)) return std::string(b) + std::string(name.substr(a.size()));
    if (StartsWith(name, b)) return std::string(a) + std::string(name.substr(b.size()));
  }
  static constexpr std::array<Pair, 2> kWords = {Pair{"Left", "Right"}, Pair{"left", "right"}};
  for (const auto& [a, b] : kWords) {
    for (const auto& [from, to] : {Pair{a, b}, Pair{b, a}}) {
      const size_t at = name.find(from);
      if (at != std::string_view::npos) {
        return std::string(name.substr(0, at)) + std::string(to) +
               std::string(name.substr(at + from.size()));
      }
    }
  }
  return "";
}

PoseClipboard CopyPose(const rig::Skeleton& skeleton, const std::vector<Vec3>& pose,
                       const std::vector<int>& bones) {
  PoseClipboard clipboard;
  for (int b : bones) clipboard[skeleton.bone(b).name] = pose[static_cast<size_t>(b)];
  return clipboard;
}

int PastePose(const rig::Skeleton& skeleton, const PoseClipboard& clipboard,
              std::vector<Vec3>* pose) {
  int matched = 0;
  for (const auto& [name, xzx] : clipboard) {
    const int bone = skeleton.FindBone(name);
    if (bone < 0) continue;
    (*pose)[static_cast<size_t>(bone)] = ClampToLimits(skeleton.bone(bone), xzx);
    ++matched;
  }
  return matched;
}

Vec3 MirrorAngles(const rig::Skeleton& skeleton, int from, int to, const Vec3& xzx,
                  const Vec3& reference) {
  const Mat3 m = Eigen::Vector3d(-1, 1, 1).asDiagonal();
  const Mat3 a = skeleton.bone(from).rest_T.linear();
  const Mat3 b = skeleton.bone(to).rest_T.linear();
  const Mat3 world = a * kinematics::EulerAnglesToRotation(xzx) * a.transpose();
  return kinematics::RotationToEulerAngles(b.transpose() * m * world * m * b, reference);
}

int PastePoseMirrored(const rig::Skeleton& skeleton, const PoseClipboard& clipboard,
                      std::vector<Vec3>* pose) {
  int matched = 0;
  for (const auto& [name, xzx] : clipboard) {
    const int from = skeleton.FindBone(name);
    const std::string mirrored = MirroredBoneName(name);
    const int to = mirrored.empty() ? from : skeleton.FindBone(mirrored);
    if (from < 0 || to < 0) continue;
    const Vec3 angles = MirrorAngles(skeleton, from, to, xzx, (*pose)[static_cast<size_t>(to)]);
    (*pose)[static_cast<size_t>(to)] = ClampToLimits(skeleton.bone(to), angles);
    ++matched;
  }
  return matched;
}

}  // namespace marionette::edit
