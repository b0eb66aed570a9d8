#include "app/ui/partial_redraw.h"

#include <glad/gl.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <string_view>

#include "app/render/software_renderer.h"

namespace marionette::app {
namespace {

constexpr int kStampPixels = 4;  // framebuffer pixels (0, 0) to (3, 0)

void ReadStampPixels(uint8_t* rgba) {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, kStampPixels, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
}

}  // namespace

std::vector<DamageRect> UiPasses(const std::vector<DamageRect>& damage,
                                 const DamageRect& view_redrawn) {
  std::vector<DamageRect> passes;
  if (!view_redrawn.empty()) passes.push_back(view_redrawn);
  for (const DamageRect& r : damage) {
    for (const DamageRect& piece : Subtract(r, view_redrawn)) passes.push_back(piece);
  }
  return passes;
}

bool PartialRedraw::SuitsRenderer(const char* renderer) {
  const char* forced = std::getenv("MARIONETTE_FULL_REDRAW");
  if (forced != nullptr && std::string_view(forced) == "1") return false;
  return render::IsSoftwareRenderer(renderer);
}

bool PartialRedraw::StampHolds() const {
  Pixels now{};
  ReadStampPixels(now.data());
  return now == stamp_;
}

PartialRedraw::Plan PartialRedraw::Begin(const ImDrawData& data,
                                         const std::optional<DamageRect>& view_damage,
                                         const DamageRect& view) {
  Plan plan;
  if (!enabled_) return plan;
  DrawnUi ui = SnapshotDrawData(data);
  if (have_last_ && StampHolds()) {
    if (std::optional<std::vector<DamageRect>> damage = UiDamage(last_ui_, ui)) {
      plan.whole = false;
      DamageRect redrawn = Intersection(view_damage.value_or(view), view);
      for (const DamageRect& r : *damage) redrawn = Union(redrawn, Intersection(r, view));
      plan.view = !redrawn.empty();
      plan.view_rect = redrawn;
      plan.ui = UiPasses(*damage, redrawn);
      ++partial_frames_;
    }
  }
  last_ui_ = std::move(ui);
  have_last_ = true;
  return plan;
}

void PartialRedraw::Stamp() {
  if (!enabled_) return;
  ReadStampPixels(stamp_.data());
  ++counter_;
  glDisable(GL_DITHER);
  glEnable(GL_SCISSOR_TEST);
  for (int p = 0; p < kStampPixels; ++p) {
    uint8_t* rgba = stamp_.data() + 4 * p;
    for (int c = 0; c < 3; ++c) {  // two bits of the counter per colour channel
      const uint32_t bits = (counter_ >> (2 * (3 * p + c))) & 3u;
      rgba[c] = static_cast<uint8_t>((rgba[c] & ~3u) | bits);
    }
    glScissor(p, 0, 1, 1);
    glClearColor(rgba[0] / 255.0F, rgba[1] / 255.0F, rgba[2] / 255.0F, rgba[3] / 255.0F);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  glDisable(GL_SCISSOR_TEST);
  glEnable(GL_DITHER);
}

}  // namespace marionette::app
