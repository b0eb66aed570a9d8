#include "core/io/rig_file.h"

namespace marionette::io {

std::string_view RigFileKindName(RigFileKind kind) {
  switch (kind) {
    case RigFileKind::kSeedRig:
      return "seed rig";
    case RigFileKind::kBvhMotion:
      return "BVH motion";
    case RigFileKind::kGltf:
      return "glTF rig";
    case RigFileKind::kKeyframeFile:
      return "keyframe file";
  }
  return "rig";
}

}  // namespace marionette::io
