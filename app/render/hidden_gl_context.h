// An OpenGL 3.3 core context on a hidden window, for drawing offscreen (marionette render, tests).
#pragma once

#include <memory>

#include "core/base/result.h"

struct GLFWwindow;

namespace marionette::render {

class HiddenGlContext {
 public:
  // Initialises GLFW, makes a hidden window's context current and loads GL. Errors when there is
  // no display or no OpenGL 3.3 core context, saying what to do ("... run under Xvfb").
  static Result<std::unique_ptr<HiddenGlContext>> Create();
  ~HiddenGlContext();
  HiddenGlContext(const HiddenGlContext&) = delete;
  HiddenGlContext& operator=(const HiddenGlContext&) = delete;

 private:
  explicit HiddenGlContext(GLFWwindow* window) : window_(window) {}
  GLFWwindow* window_;
};

}  // namespace marionette::render
