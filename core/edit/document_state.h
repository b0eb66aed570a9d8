// The editable part of a document: everything commands change and undo restores.
#pragma once

#include <vector>

#include "core/animation/time_range.h"
#include "core/animation/track.h"
#include "core/base/math_types.h"
#include "core/rig/ik_handle_setup.h"

namespace marionette::edit {

struct DocumentState {
  animation::Clip clip;  // keyframe tracks, one per keyed bone
  // Every clip of the document in its file's order (a glTF file's animations), the edited one's
  // place (clip_index) holding an empty clip: `clip` is that one. Empty for a document of one
  // clip made without a file.
  std::vector<animation::Clip> clips;
  int clip_index = 0;
  animation::TimeRange range;               // fps and playback range
  std::vector<rig::IkHandleSetup> handles;  // IK handles, at most one per bone
  // The unkeyed pose being edited (#bones xzx degrees), or empty when the pose is the clip's.
  // Like Blender, it is shown until the playhead moves (Editor discards it then).
  std::vector<Vec3> pose_override;
  // The unkeyed bone translations being edited (#bones, canonical frames: the G tool), or empty
  // when they are the clip's; discarded with pose_override.
  std::vector<Vec3> translation_override;

  bool operator==(const DocumentState&) const = default;
};

}  // namespace marionette::edit
