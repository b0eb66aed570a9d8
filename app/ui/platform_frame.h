// The platform glue of one editor frame: Dear ImGui's GLFW and OpenGL 3 backends, the
// framebuffer, presenting, and the window title.
#pragma once

#include <GLFW/glfw3.h>

#include <string>
#include <vector>

#include "app/ui/damage_rect.h"

namespace marionette::app {

struct FramebufferSize {
  int width = 0, height = 0;  // framebuffer pixels
  double scale = 1;           // framebuffer pixels per window pixel
};

// Starts the UI frame (both backends, then ImGui::NewFrame).
void BeginPlatformFrame();
// Ends the UI layout (ImGui::Render); the framebuffer's size for drawing the 3D view.
FramebufferSize EndPlatformLayout(GLFWwindow* window);
// Draws the UI over the 3D view (in the framebuffer EndPlatformLayout measured): all of it, or only
// within the rectangles *within (display coordinates; partial_redraw.h), each a pass of the whole
// draw data with every clip rectangle cut to it.
void DrawPlatformUi(const FramebufferSize& framebuffer,
                    const std::vector<DamageRect>* within = nullptr);
void SwapPlatformBuffers(GLFWwindow* window);

// Sets the window's title when it differs from *shown (which then holds it).
void SetWindowTitle(GLFWwindow* window, const std::string& title, std::string* shown);

}  // namespace marionette::app
