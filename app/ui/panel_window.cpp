#include "app/ui/panel_window.h"

namespace marionette::app {

bool BeginPanelWindow(const char* name, const ImVec2& pos, const ImVec2& size,
                      ImGuiWindowFlags extra_flags) {
  ImGui::SetNextWindowPos(pos, ImGuiCond_Always);
  ImGui::SetNextWindowSize(size, ImGuiCond_Always);
  return ImGui::Begin(name, nullptr, kPanelWindowFlags | extra_flags);
}

}  // namespace marionette::app
