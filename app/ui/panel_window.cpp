#include "app/ui/panel_window.h"

#include <glad/gl.h>

#include <cmath>
#include <vector>

namespace marionette::app {
namespace {

struct PanelArea {
  ImVec2 min, max;  // screen pixels, top-left origin
};

std::vector<PanelArea>& Panels() {
  static std::vector<PanelArea> panels;
  return panels;
}

}  // namespace

void BeginPanelFrame() { Panels().clear(); }

void NotePanelArea(const ImVec2& min, const ImVec2& max) { Panels().push_back({min, max}); }

bool BeginPanelWindow(const char* name, const ImVec2& pos, const ImVec2& size,
                      ImGuiWindowFlags extra_flags) {
  ImGui::SetNextWindowPos(pos, ImGuiCond_Always);
  ImGui::SetNextWindowSize(size, ImGuiCond_Always);
  NotePanelArea(pos, ImVec2(pos.x + size.x, pos.y + size.y));
  return ImGui::Begin(name, nullptr, kPanelWindowFlags | extra_flags);
}

void ClearPanelBackgrounds(int framebuffer_height, float scale, const render::PixelRect* within) {
  const ImVec4 color = ImGui::GetStyleColorVec4(ImGuiCol_WindowBg);
  glClearColor(color.x, color.y, color.z, 1.0F);
  glEnable(GL_SCISSOR_TEST);
  for (const PanelArea& area : Panels()) {
    const int x0 = static_cast<int>(std::floor(area.min.x * scale));
    const int x1 = static_cast<int>(std::ceil(area.max.x * scale));
    const int y0 = static_cast<int>(std::floor(area.min.y * scale));
    const int y1 = static_cast<int>(std::ceil(area.max.y * scale));
    render::PixelRect r{x0, framebuffer_height - y1, x1 - x0, y1 - y0};
    if (within != nullptr) r = render::Intersection(r, *within);
    if (r.empty()) continue;
    glScissor(r.x, r.y, r.width, r.height);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  glDisable(GL_SCISSOR_TEST);
}

}  // namespace marionette::app
