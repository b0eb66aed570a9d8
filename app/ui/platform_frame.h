// The platform glue of one editor frame: Dear ImGui's GLFW and OpenGL 3 backends, the
// framebuffer, presenting, and the window title.
#pragma once

#include <GLFW/glfw3.h>

#include <string>

namespace marionette::app {

struct FramebufferSize {
  int width = 0, height = 0;  // framebuffer pixels
  double scale = 1;           // framebuffer pixels per window pixel
};

// Starts the UI frame (both backends, then ImGui::NewFrame).
void BeginPlatformFrame();
// Ends the UI layout (ImGui::Render); the framebuffer's size for drawing the 3D view.
FramebufferSize EndPlatformLayout(GLFWwindow* window);
// Draws the UI over the 3D view (in the framebuffer EndPlatformLayout measured) and swaps the
// buffers.
void PresentPlatformFrame(GLFWwindow* window, const FramebufferSize& framebuffer);

// Sets the window's title when it differs from *shown (which then holds it).
void SetWindowTitle(GLFWwindow* window, const std::string& title, std::string* shown);

}  // namespace marionette::app
