// How far one frame of an interactive IK drag may change a channel (FastSolverOptions::
// max_change_degrees), so a limb never jumps while the mouse moves a little.
#pragma once

#include <algorithm>

namespace marionette::ik {

// Degrees a channel may change in a frame whose target moved by at most 1 % of the rig's size.
inline constexpr double kDragChangeDegrees = 10.0;

// kDragChangeDegrees, scaled up in proportion when the target moved more than 1 % of the rig
// size since the last frame (a fast mouse may move the limb as fast). `target_motion` and
// `rig_size` in rig units.
inline double DragChangeCap(double target_motion, double rig_size) {
  return kDragChangeDegrees * std::max(1.0, target_motion / (0.01 * rig_size));
}

}  // namespace marionette::ik
