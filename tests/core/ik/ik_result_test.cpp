// The stop reasons' names, as `ik` writes them.
#include "core/ik/ik_result.h"

#include <gtest/gtest.h>

namespace marionette::ik {
namespace {

TEST(IkResult, EachStopReasonHasItsName) {
  EXPECT_EQ(StopReasonName(StopReason::kConverged), "converged");
  EXPECT_EQ(StopReasonName(StopReason::kStalled), "stalled");
  EXPECT_EQ(StopReasonName(StopReason::kLimit), "limit");
  EXPECT_EQ(StopReasonName(StopReason::kBudget), "budget");
  EXPECT_EQ(IkResult().stop_reason, StopReason::kBudget);
}

}  // namespace
}  // namespace marionette::ik
