#include "app/ui/partial_redraw.h"

#include <gtest/gtest.h>

#include <cstdlib>

namespace marionette::app {
namespace {

// Software rasterisers redraw in part; a hardware renderer, an unknown one, or the environment's
// MARIONETTE_FULL_REDRAW=1 draws every frame whole.
TEST(PartialRedraw, SuitsSoftwareRenderersUnlessTheEnvironmentSaysOtherwise) {
  unsetenv("MARIONETTE_FULL_REDRAW");
  EXPECT_TRUE(PartialRedraw::SuitsRenderer("llvmpipe (LLVM 15.0.6, 256 bits)"));
  EXPECT_TRUE(PartialRedraw::SuitsRenderer("softpipe"));
  EXPECT_FALSE(PartialRedraw::SuitsRenderer("NVIDIA H100 80GB HBM3/PCIe/SSE2"));
  EXPECT_FALSE(PartialRedraw::SuitsRenderer(nullptr));
  setenv("MARIONETTE_FULL_REDRAW", "1", 1);
  EXPECT_FALSE(PartialRedraw::SuitsRenderer("llvmpipe (LLVM 15.0.6, 256 bits)"));
  setenv("MARIONETTE_FULL_REDRAW", "0", 1);
  EXPECT_TRUE(PartialRedraw::SuitsRenderer("llvmpipe (LLVM 15.0.6, 256 bits)"));
  unsetenv("MARIONETTE_FULL_REDRAW");
}

// Off, or before any frame, every plan is whole (no OpenGL is needed to say so).
TEST(PartialRedraw, AFrameWithoutAnEarlierOneIsWhole) {
  ImDrawData empty;
  PartialRedraw off(false);
  const PartialRedraw::Plan plan = off.Begin(empty, DamageRect{}, DamageRect{0, 0, 10, 10});
  EXPECT_TRUE(plan.whole);
  EXPECT_TRUE(plan.view);
  EXPECT_EQ(off.partial_frames(), 0);
}

}  // namespace
}  // namespace marionette::app
