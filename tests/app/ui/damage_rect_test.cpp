#include "app/ui/damage_rect.h"

#include <gtest/gtest.h>

namespace marionette::app {
namespace {

TEST(DamageRect, SubtractLeavesTheDisjointPiecesAroundTheHole) {
  const DamageRect r{0, 0, 100, 50};
  const std::vector<DamageRect> pieces = Subtract(r, DamageRect{20, 10, 60, 80});
  ASSERT_EQ(pieces.size(), 3u);  // nothing below: the hole reaches past the bottom
  EXPECT_EQ(pieces[0], (DamageRect{0, 0, 100, 10}));
  EXPECT_EQ(pieces[1], (DamageRect{0, 10, 20, 50}));
  EXPECT_EQ(pieces[2], (DamageRect{60, 10, 100, 50}));
  EXPECT_EQ(Subtract(r, DamageRect{200, 0, 300, 10}), std::vector<DamageRect>{r});
  EXPECT_TRUE(Subtract(r, DamageRect{-1, -1, 101, 51}).empty());
}

// 1280 × 800 at scale 1: display row 0 is framebuffer row 799.
TEST(DamageRect, FramebufferPixelsAndDisplayCoordinatesCoverEachOther) {
  const render::PixelRect pixels = ToFramebuffer(DamageRect{10, 20, 30, 60}, 1.0, 800);
  EXPECT_EQ(pixels, (render::PixelRect{10, 740, 20, 40}));
  EXPECT_EQ(ToDisplay(pixels, 1.0, 800), (DamageRect{10, 20, 30, 60}));
  // Scale 1.5: whole framebuffer pixels covering the rectangle, and back.
  EXPECT_EQ(ToFramebuffer(DamageRect{1, 1, 3, 3}, 1.5, 300), (render::PixelRect{1, 295, 4, 4}));
  EXPECT_EQ(ToDisplay(render::PixelRect{1, 295, 4, 4}, 1.5, 300), (DamageRect{0, 0, 4, 4}));
}

// The backend truncates a clip rectangle's edges; cut to a pass, the clip gives the backend's own
// box cut to the pass, not one rounded otherwise: no column cleared and left undrawn, none drawn
// that a whole frame leaves out.
TEST(DamageRect, ACutClipRectangleGivesTheBackendsBoxCutToThePass) {
  const ImVec2 offset(0, 0), one(1, 1), one_and_half(1.5F, 1.5F);
  for (const ImVec2& scale : {one, one_and_half}) {
    const int height = scale.x == 1 ? 800 : 1200;
    for (const ImVec4& clip : {ImVec4(166.87F, 10.2F, 300.5F, 200.7F), ImVec4(0, 0, 1280, 800),
                               ImVec4(199.5F, 99.25F, 200.25F, 120.5F)}) {
      const render::PixelRect box = BackendScissor(clip, offset, scale, height);
      for (const render::PixelRect& pass :
           {render::PixelRect{200, 0, 100, 1200}, render::PixelRect{0, 500, 250, 80},
            render::PixelRect{0, 0, 2000, 2000}}) {
        const ImVec4 cut = CutClipRect(clip, pass, offset, scale, height);
        EXPECT_EQ(BackendScissor(cut, offset, scale, height), render::Intersection(box, pass))
            << clip.x << " " << clip.z << " in " << pass.x << " " << pass.width << " at "
            << scale.x;
      }
    }
  }
  // A clip reaching past the framebuffer's corner (a modal's dimming: one pixel beyond every
  // edge), cut to a pass at the corner: the pass's pixels, from row and column 0.
  const ImVec4 dimming(-1, -1, 1281, 801);
  const render::PixelRect corner{0, 0, 40, 30};
  EXPECT_EQ(BackendScissor(CutClipRect(dimming, corner, offset, one, 800), offset, one, 800),
            corner);
  // Apart: the backend skips the command.
  const ImVec4 none =
      CutClipRect(ImVec4(0, 0, 10, 10), render::PixelRect{100, 100, 5, 5}, offset, one, 800);
  EXPECT_TRUE(BackendScissor(none, offset, one, 800).empty());
}

}  // namespace
}  // namespace marionette::app
