#include "app/ui/platform_frame.h"

#include <glad/gl.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <cstdint>

#include "app/ui/key_queue.h"
#include "app/ui/panel_window.h"

namespace marionette::app {
namespace {

// Dear ImGui draws its glyphs at whole pixels and its fills from a white texel's centre, so the
// font atlas sampled nearest gives the pixels linear filtering gives, and Mesa llvmpipe samples it
// for much less (about 3 ms of the default character's frame, docs/PERFORMANCE.md). The backend
// makes the atlas on its first frame, and again whenever the fonts are rebuilt.
void SampleFontAtlasNearest() {
  static ImTextureID filtered = nullptr;
  const ImTextureID atlas = ImGui::GetIO().Fonts->TexID;
  if (atlas == nullptr || atlas == filtered) return;
  GLint bound = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
  glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(reinterpret_cast<intptr_t>(atlas)));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(bound));
  filtered = atlas;
}

}  // namespace

void BeginPlatformFrame() {
  BeginKeyFrame();
  BeginPanelFrame();
  ImGui_ImplOpenGL3_NewFrame();
  SampleFontAtlasNearest();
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

void PresentPlatformFrame(GLFWwindow* window, const FramebufferSize& framebuffer) {
  ClearPanelBackgrounds(framebuffer.height, static_cast<float>(framebuffer.scale));
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  glfwSwapBuffers(window);
}

void SetWindowTitle(GLFWwindow* window, const std::string& title, std::string* shown) {
  if (title == *shown) return;
  glfwSetWindowTitle(window, title.c_str());
  *shown = title;
}

}  // namespace marionette::app
