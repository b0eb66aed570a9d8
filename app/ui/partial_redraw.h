// PartialRedraw: on a software rasteriser (Mesa llvmpipe), a frame redraws only what changed since
// the last presented frame and keeps the rest of its pixels, which stay in the back buffer after
// the swap: the 3D view when its scene changed (within the rectangle its moving things cover,
// SceneRenderer::DrawnRect, when camera and grid stayed) or when UI over it changed, and the
// rectangles where the UI's draw data differs (ui_damage.h), the UI drawn again within them over
// freshly cleared panel backgrounds. The result is the frame drawn whole, pixel for pixel
// (EditorEndToEnd.APartialRedrawGivesThePixelsOfAWholeOne).
//
// OpenGL does not promise that the back buffer keeps the presented frame (GLX has no buffer age
// here), so the frame checks: just before each swap, Stamp() sets the two low bits of each colour
// channel of four pixels in the bottom-left corner to a frame counter (invisible: at most 3/255 of
// a channel), and remembers the four pixels; the next frame is partial only if the back buffer
// still holds exactly those four. A driver that flips buffers fails it, and the frame is drawn
// whole (such a driver pays for a snapshot of the UI and two reads of the four pixels a frame,
// for nothing); the frame after a resize or an exposure is drawn whole too (Invalidate).
#pragma once

#include <imgui.h>

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "app/ui/ui_damage.h"

namespace marionette::app {

// The passes that draw the UI of a partial frame (display coordinates): view_redrawn (the part of
// the 3D view redrawn, which holds every damaged rectangle's part of the view) and the parts of
// the damaged rectangles outside it. Over the 3D view no two passes meet: the UI there is
// translucent over the 3D pixels, and a second pass would blend it twice. Elsewhere passes may
// overlap: each clears the panels' backgrounds under it first.
std::vector<DamageRect> UiPasses(const std::vector<DamageRect>& damage,
                                 const DamageRect& view_redrawn);

class PartialRedraw {
 public:
  // What a frame that differs from the presented one draws.
  struct Plan {
    bool whole = true;           // everything, as without partial redraws
    bool view = true;            // the 3D view, within view_rect when !whole
    DamageRect view_rect;        // display coordinates
    std::vector<DamageRect> ui;  // !whole: the UI's passes (UiPasses, display coordinates)
    bool nothing() const { return !whole && !view && ui.empty(); }
  };

  // enabled: the renderer keeps nothing of a frame it is not asked to draw anyway (software);
  // off, every plan is whole.
  explicit PartialRedraw(bool enabled) : enabled_(enabled) {}

  // Whether partial redraws suit `renderer` (GL_RENDERER): a software rasteriser, unless the
  // environment sets MARIONETTE_FULL_REDRAW=1.
  static bool SuitsRenderer(const char* renderer);

  // The plan for this frame, whose UI is `data`; view: the 3D view's area; view_damage: the part
  // of it whose pixels the scene changed (empty when the scene is the presented one; nullopt: all
  // of it), both in display coordinates. The part of the view under changed UI is redrawn too,
  // and the UI over a redrawn part. Reads the back buffer's stamp, so call it before anything of
  // the frame is drawn, with the window's framebuffer bound.
  Plan Begin(const ImDrawData& data, const std::optional<DamageRect>& view_damage,
             const DamageRect& view);
  // Marks the frame in the back buffer (see above); call after drawing, just before the swap.
  void Stamp();
  // The window was exposed or resized: the next frame is drawn whole.
  void Invalidate() { have_last_ = false; }

  bool enabled() const { return enabled_; }
  long partial_frames() const { return partial_frames_; }

 private:
  using Pixels = std::array<uint8_t, 16>;  // four RGBA pixels
  bool StampHolds() const;

  bool enabled_;
  bool have_last_ = false;  // last_ui_ and the stamp describe the back buffer
  DrawnUi last_ui_;
  Pixels stamp_{};
  uint32_t counter_ = 0;
  long partial_frames_ = 0;
};

}  // namespace marionette::app
