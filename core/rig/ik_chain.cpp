#include "core/rig/ik_chain.h"

#include <cassert>

namespace marionette::rig {

std::vector<int> ChainBones(const Skeleton& skeleton, int bone, int chain) {
  assert(bone >= 0 && bone < skeleton.size() && chain >= 0);
  std::vector<int> bones;
  for (int b = bone; b >= 0 && (chain == 0 || static_cast<int>(bones.size()) <= chain);
       b = skeleton.bone(b).parent) {
    bones.push_back(b);
  }
  return bones;
}

}  // namespace marionette::rig
