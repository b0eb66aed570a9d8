// An OpenGL 3.3 core context with no window and no display server, through EGL: the first EGL
// device (EGL_EXT_platform_device) that gives one, else EGL's default display. libEGL is loaded
// at run time (glad's EGL loader), so the program builds without EGL's development files and
// says what is missing where there is no EGL. For GPU benchmarks on machines without X
// (scripts/gpu_bench.sh).
#pragma once

#include <memory>
#include <string>

#include "core/base/result.h"

namespace marionette::bench {

class HeadlessEglContext {
 public:
  // Makes the context current and loads OpenGL (glad) through eglGetProcAddress.
  static Result<std::unique_ptr<HeadlessEglContext>> Create();
  ~HeadlessEglContext();
  HeadlessEglContext(const HeadlessEglContext&) = delete;
  HeadlessEglContext& operator=(const HeadlessEglContext&) = delete;

  // Which display gave the context ("EGL device 0 of 2", "EGL default display").
  const std::string& source() const { return source_; }

 private:
  HeadlessEglContext() = default;
  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
  void* surface_ = nullptr;  // EGLSurface: a 16 × 16 pbuffer where surfaceless is unsupported
  unsigned framebuffer_ = 0, color_ = 0;  // GLuint: the bound framebuffer (surfaceless has none)
  std::string source_;
};

}  // namespace marionette::bench
