// An IK handle as the document stores it: which bone's tip can be dragged, and whether it is
// pinned (held in place while other handles are dragged).
#pragma once

#include <span>
#include <vector>

namespace marionette::rig {

struct IkHandleSetup {
  int bone = -1;  // skeleton index
  bool pinned = false;
  bool operator==(const IkHandleSetup&) const = default;
};

// The handle on `bone` among `handles`, or nullptr.
inline const IkHandleSetup* FindHandle(std::span<const IkHandleSetup> handles, int bone) {
  for (const IkHandleSetup& handle : handles) {
    if (handle.bone == bone) return &handle;
  }
  return nullptr;
}

}  // namespace marionette::rig
