#include "app/ui/platform_frame.h"

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

namespace marionette::app {

void BeginPlatformFrame() {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

FramebufferSize EndPlatformLayout(GLFWwindow* window) {
  ImGui::Render();
  FramebufferSize size;
  glfwGetFramebufferSize(window, &size.width, &size.height);
  const float display_width = ImGui::GetIO().DisplaySize.x;
  size.scale = display_width > 0 ? size.width / display_width : 1;
  return size;
}

void PresentPlatformFrame(GLFWwindow* window) {
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  glfwSwapBuffers(window);
}

void SetWindowTitle(GLFWwindow* window, const std::string& title, std::string* shown) {
  if (title == *shown) return;
  glfwSetWindowTitle(window, title.c_str());
  *shown = title;
}

}  // namespace marionette::app
