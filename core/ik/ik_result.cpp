#include "core/ik/ik_result.h"

namespace marionette::ik {

std::string_view StopReasonName(StopReason reason) {
  switch (reason) {
    case StopReason::kConverged:
      return "converged";
    case StopReason::kStalled:
      return "stalled";
    case StopReason::kLimit:
      return "limit";
    case StopReason::kBudget:
      return "budget";
  }
  return "budget";
}

}  // namespace marionette::ik
