#include "app/render/hidden_gl_context.h"

#include <GLFW/glfw3.h>  // GLFW_INCLUDE_NONE (marionette_gui_deps): glad declares OpenGL
#include <glad/gl.h>

namespace marionette::render {

Result<std::unique_ptr<HiddenGlContext>> HiddenGlContext::Create() {
  if (glfwInit() == GLFW_FALSE) {
    return Error{
        "OpenGL needs a display, and none was found (set DISPLAY, or run under Xvfb: "
        "xvfb-run marionette ...)"};
  }
  glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(16, 16, "marionette", nullptr, nullptr);
  if (window == nullptr) {
    glfwTerminate();
    return Error{"the display gives no OpenGL 3.3 core context"};
  }
  glfwMakeContextCurrent(window);
  if (gladLoadGL(glfwGetProcAddress) == 0) {
    glfwDestroyWindow(window);
    glfwTerminate();
    return Error{"OpenGL functions could not be loaded"};
  }
  return std::unique_ptr<HiddenGlContext>(new HiddenGlContext(window));
}

HiddenGlContext::~HiddenGlContext() {
  glfwDestroyWindow(window_);
  glfwTerminate();
}

}  // namespace marionette::render
