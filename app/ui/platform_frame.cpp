#include "app/ui/platform_frame.h"

#include <glad/gl.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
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

void DrawPlatformUi(const FramebufferSize& framebuffer, const std::vector<DamageRect>* within) {
  ImDrawData* data = ImGui::GetDrawData();
  const float scale = static_cast<float>(framebuffer.scale);
  if (within == nullptr) {
    ClearPanelBackgrounds(framebuffer.height, scale);
    ImGui_ImplOpenGL3_RenderDrawData(data);
    return;
  }
  // The backend's framebuffer height, which its scissor boxes count from.
  const int height = static_cast<int>(data->DisplaySize.y * data->FramebufferScale.y);
  std::vector<ImVec4> clips;  // every command's own clip rectangle, restored after the passes
  for (int n = 0; n < data->CmdListsCount; ++n) {
    for (const ImDrawCmd& cmd : data->CmdLists[n]->CmdBuffer) clips.push_back(cmd.ClipRect);
  }
  for (const DamageRect& pass : *within) {
    const render::PixelRect pixels = ToFramebuffer(pass, framebuffer.scale, framebuffer.height);
    ClearPanelBackgrounds(framebuffer.height, scale, &pixels);
    size_t i = 0;
    for (int n = 0; n < data->CmdListsCount; ++n) {
      for (ImDrawCmd& cmd : data->CmdLists[n]->CmdBuffer) {
        cmd.ClipRect =
            CutClipRect(clips[i++], pixels, data->DisplayPos, data->FramebufferScale, height);
      }
    }
    ImGui_ImplOpenGL3_RenderDrawData(data);
  }
  size_t i = 0;
  for (int n = 0; n < data->CmdListsCount; ++n) {
    for (ImDrawCmd& cmd : data->CmdLists[n]->CmdBuffer) cmd.ClipRect = clips[i++];
  }
}

void SwapPlatformBuffers(GLFWwindow* window) { glfwSwapBuffers(window); }

void SetWindowTitle(GLFWwindow* window, const std::string& title, std::string* shown) {
  if (title == *shown) return;
  glfwSetWindowTitle(window, title.c_str());
  *shown = title;
}

}  // namespace marionette::app
