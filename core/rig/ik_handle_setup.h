// An IK handle as the document stores it: which bone's tip can be dragged, and whether it is
// pinned (held in place while other handles are dragged).
#pragma once

#include <vector>

namespace marionette::rig {

struct IkHandleSetup {
  int bone = -1;  // skeleton index
  bool pinned = false;
  bool operator==(const IkHandleSetup&) const = default;
};

}  // namespace marionette::rig
