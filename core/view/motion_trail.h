// The motion trail: where a bone's tip goes over the document's frame range, cached per document
// revision and bone (each recomputation costs forward kinematics per frame).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/base/math_types.h"
#include "core/edit/document.h"

namespace marionette::view {

class MotionTrail {
 public:
  // Posed-space tip positions of `bone`, one per frame from range.start_frame to end_frame, the
  // clip evaluated at each frame's time (the pose override is not part of the trail).
  const std::vector<Vec3>& Points(const edit::Document& document, int bone);

 private:
  std::optional<uint64_t> revision_;  // nothing: not computed yet
  int bone_ = -1;
  std::vector<Vec3> points_;
};

}  // namespace marionette::view
