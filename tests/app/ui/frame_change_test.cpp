#include "app/ui/frame_change.h"

#include <gtest/gtest.h>

namespace marionette::app {
namespace {

// The first frame is always drawn; the same bytes again are not; other bytes are, and become the
// ones compared; after Invalidate the same bytes are drawn once more.
TEST(FrameChange, DrawsOnlyWhatDiffersFromThePresentedFrame) {
  FrameChange change;
  EXPECT_TRUE(change.Differs("a"));
  EXPECT_FALSE(change.Differs("a"));
  EXPECT_TRUE(change.Differs("b"));
  EXPECT_FALSE(change.Differs("b"));
  EXPECT_TRUE(change.Differs("a"));
  change.Invalidate();
  EXPECT_TRUE(change.Differs("a"));
  EXPECT_FALSE(change.Differs("a"));
}

}  // namespace
}  // namespace marionette::app
