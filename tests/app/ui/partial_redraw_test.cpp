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

// The view's redrawn part is one pass, which holds every damaged rectangle's part of the view;
// the rest of each rectangle comes in passes outside it, so no UI over the view is drawn twice.
TEST(UiPasses, OverTheViewOnlyOnePassAndEveryDamagedPixelInOne) {
  const DamageRect view{230, 20, 990, 570};
  const std::vector<DamageRect> damage = {{700, 560, 760, 700},   // the playhead, into the view
                                          {0, 30, 250, 60},       // an outliner row, into it
                                          {1000, 40, 1200, 60}};  // the properties, outside it
  const DamageRect redrawn =
      Union(DamageRect{400, 100, 600, 500},  // the mesh moved
            Union(Intersection(damage[0], view), Intersection(damage[1], view)));
  const std::vector<DamageRect> passes = UiPasses(damage, redrawn);
  ASSERT_FALSE(passes.empty());
  EXPECT_EQ(passes[0], redrawn);
  for (size_t i = 1; i < passes.size(); ++i) {
    EXPECT_TRUE(Intersection(passes[i], view).empty()) << i;
    EXPECT_TRUE(Intersection(passes[i], redrawn).empty()) << i;
  }
  for (const DamageRect& d : damage) {  // every pixel of the damage lies in some pass
    for (float x = d.x0 + 0.5F; x < d.x1; x += 1) {
      for (float y = d.y0 + 0.5F; y < d.y1; y += 1) {
        bool covered = false;
        for (const DamageRect& p : passes)
          covered |= p.x0 <= x && x < p.x1 && p.y0 <= y && y < p.y1;
        ASSERT_TRUE(covered) << x << " " << y;
      }
    }
  }
  EXPECT_EQ(UiPasses(damage, DamageRect{}).size(), damage.size());  // nothing of the view redrawn
}

}  // namespace
}  // namespace marionette::app
