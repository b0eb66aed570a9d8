// The fixed windows of the editor's layout: placed and sized by the caller every frame, never
// moved, resized, collapsed, saved to imgui.ini or raised over the others.
// Their backgrounds are not drawn by Dear ImGui (a blended, textured rectangle per window, which
// a software rasteriser pays for on every pixel) but cleared by OpenGL before the UI is drawn
// (ClearPanelBackgrounds): the same colour, opaque.
#pragma once

#include <imgui.h>

#include "app/render/screen_rect.h"

namespace marionette::app {

inline constexpr ImGuiWindowFlags kPanelWindowFlags =
    ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
    ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus |
    ImGuiWindowFlags_NoBackground;

// Begins the window `name` at `pos` with `size` (screen pixels) and kPanelWindowFlags plus
// `extra_flags`, and notes its area for ClearPanelBackgrounds. Returns whether its contents are
// visible; call ImGui::End() in either case.
bool BeginPanelWindow(const char* name, const ImVec2& pos, const ImVec2& size,
                      ImGuiWindowFlags extra_flags = 0);

// Notes an area that ClearPanelBackgrounds clears with the panels, for a window of Dear ImGui's
// own drawing (the main menu bar) whose edges are blended over what lies beneath.
void NotePanelArea(const ImVec2& min, const ImVec2& max);

// Forgets the panels of the last frame (a frame that is not drawn never clears them). Call at
// the start of every frame, before the first BeginPanelWindow.
void BeginPanelFrame();

// Clears the area of every panel begun this frame to the style's window colour (made opaque), in
// the bound framebuffer of `framebuffer_height` pixels with `scale` framebuffer pixels per screen
// pixel; only within `within` (framebuffer pixels) when given. Call after the 3D view, before the
// UI's draw data.
void ClearPanelBackgrounds(int framebuffer_height, float scale,
                           const render::PixelRect* within = nullptr);

}  // namespace marionette::app
