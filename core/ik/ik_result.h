// What an IK solve returns, for both solvers.
#pragma once

#include <string_view>
#include <vector>

#include "core/base/math_types.h"

namespace marionette::ik {

enum class StopReason {
  kConverged,  // every residual tip within the tolerance of its target
  kStalled,    // no decrease possible (a local minimum, or an unreachable target reached toward)
  kLimit,      // stationary with joints held at their limits
  kBudget,     // iteration or time budget used up
};

// "converged", "stalled", "limit", "budget".
std::string_view StopReasonName(StopReason reason);

struct IkResult {
  std::vector<Vec3> xzx;  // #bones angles, degrees, within the limits
  double energy = 0.0;    // E at xzx
  // The largest distance of a residual tip from its target, or of a held rotation's residual
  // (held_rotations.h; the seed solver holds tips only), rig units.
  double residual = 0.0;
  int iterations = 0;
  double seconds = 0.0;  // wall time of the solve
  StopReason stop_reason = StopReason::kBudget;
};

}  // namespace marionette::ik
