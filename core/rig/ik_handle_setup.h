// An IK handle as the document stores it: which bone's tip can be dragged, how far up the
// skeleton a drag may reach, and whether it is pinned (held in place while other handles are
// dragged).
#pragma once

#include <span>
#include <vector>

namespace marionette::rig {

struct IkHandleSetup {
  int bone = -1;  // skeleton index
  bool pinned = false;
  // The bones a drag of this handle (or holding its pin) may move: its bone and at most `chain`
  // ancestors; 0 = every ancestor up to the root (Blender's chain_count minus one).
  int chain = 0;
  // A pin holds its bone's position and orientation (planted, 6 DOF); position_only holds just
  // the tip, and the bone may turn about it.
  bool position_only = false;
  bool operator==(const IkHandleSetup&) const = default;
};

// The handle on `bone` among `handles`, or nullptr.
inline const IkHandleSetup* FindHandle(std::span<const IkHandleSetup> handles, int bone) {
  for (const IkHandleSetup& handle : handles) {
    if (handle.bone == bone) return &handle;
  }
  return nullptr;
}

// The bones of `handles`, in order.
inline std::vector<int> HandleBones(std::span<const IkHandleSetup> handles) {
  std::vector<int> bones;
  for (const IkHandleSetup& handle : handles) bones.push_back(handle.bone);
  return bones;
}

}  // namespace marionette::rig
