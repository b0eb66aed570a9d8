// The fixed windows of the editor's layout: placed and sized by the caller every frame, never
// moved, resized, collapsed, saved to imgui.ini or raised over the others.
#pragma once

#include <imgui.h>

namespace marionette::app {

inline constexpr ImGuiWindowFlags kPanelWindowFlags =
    ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
    ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus;

// Begins the window `name` at `pos` with `size` (screen pixels) and kPanelWindowFlags plus
// `extra_flags`. Returns whether its contents are visible; call ImGui::End() in either case.
bool BeginPanelWindow(const char* name, const ImVec2& pos, const ImVec2& size,
                      ImGuiWindowFlags extra_flags = 0);

}  // namespace marionette::app
