#include "bench/headless_egl_context.h"

#include <glad/egl.h>
#include <glad/gl.h>

#include <cstring>
#include <vector>

namespace marionette::bench {
namespace {

constexpr int kMaxDevices = 16;

struct Candidate {
  EGLDisplay display;
  std::string source;
};

std::vector<Candidate> Displays() {
  std::vector<Candidate> out;
  if (eglQueryDevicesEXT != nullptr && eglGetPlatformDisplayEXT != nullptr) {
    EGLDeviceEXT devices[kMaxDevices];
    EGLint count = 0;
    if (eglQueryDevicesEXT(kMaxDevices, devices, &count) == EGL_TRUE) {
      for (EGLint i = 0; i < count; ++i) {
        out.push_back({eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr),
                       "EGL device " + std::to_string(i) + " of " + std::to_string(count)});
      }
    }
  }
  out.push_back({eglGetDisplay(EGL_DEFAULT_DISPLAY), "EGL default display"});
  return out;
}

bool HasExtension(EGLDisplay display, const char* name) {
  const char* list = eglQueryString(display, EGL_EXTENSIONS);
  return list != nullptr && std::strstr(list, name) != nullptr;
}

}  // namespace

Result<std::unique_ptr<HeadlessEglContext>> HeadlessEglContext::Create() {
  if (gladLoaderLoadEGL(EGL_NO_DISPLAY) == 0) {
    return Error{"libEGL.so.1 could not be loaded (install libegl1 and the GPU's EGL driver)"};
  }
  for (const Candidate& candidate : Displays()) {
    EGLDisplay display = candidate.display;
    if (display == EGL_NO_DISPLAY || eglInitialize(display, nullptr, nullptr) == EGL_FALSE) {
      continue;
    }
    gladLoaderLoadEGL(display);  // the display's own extensions
    const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE,
                                        EGL_PBUFFER_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configs = 0;
    if (eglBindAPI(EGL_OPENGL_API) == EGL_FALSE ||
        eglChooseConfig(display, config_attributes, &config, 1, &configs) == EGL_FALSE ||
        configs == 0) {
      eglTerminate(display);
      continue;
    }
    const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                         3,
                                         EGL_CONTEXT_MINOR_VERSION,
                                         3,
                                         EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                         EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                         EGL_NONE};
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attributes);
    if (context == EGL_NO_CONTEXT) {
      eglTerminate(display);
      continue;
    }
    EGLSurface surface = EGL_NO_SURFACE;
    if (!HasExtension(display, "EGL_KHR_surfaceless_context")) {
      const EGLint pbuffer[] = {EGL_WIDTH, 16, EGL_HEIGHT, 16, EGL_NONE};
      surface = eglCreatePbufferSurface(display, config, pbuffer);
    }
    if (eglMakeCurrent(display, surface, surface, context) == EGL_FALSE ||
        gladLoadGL(reinterpret_cast<GLADloadfunc>(eglGetProcAddress)) == 0) {
      if (surface != EGL_NO_SURFACE) eglDestroySurface(display, surface);
      eglDestroyContext(display, context);
      eglTerminate(display);
      continue;
    }
    // A surfaceless context has no default framebuffer, and a draw needs a complete one even
    // with rasterisation off: a 16 × 16 colour buffer stays bound.
    GLuint framebuffer = 0, color = 0;
    glGenFramebuffers(1, &framebuffer);
    glGenRenderbuffers(1, &color);
    glBindRenderbuffer(GL_RENDERBUFFER, color);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 16, 16);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
    std::unique_ptr<HeadlessEglContext> out(new HeadlessEglContext());
    out->framebuffer_ = framebuffer;
    out->color_ = color;
    out->display_ = display;
    out->context_ = context;
    out->surface_ = surface;
    out->source_ = candidate.source;
    return out;
  }
  return Error{
      "no EGL display gives an OpenGL 3.3 core context (is the GPU's EGL driver installed?)"};
}

HeadlessEglContext::~HeadlessEglContext() {
  glDeleteFramebuffers(1, &framebuffer_);
  glDeleteRenderbuffers(1, &color_);
  eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  if (surface_ != EGL_NO_SURFACE) eglDestroySurface(display_, surface_);
  eglDestroyContext(display_, context_);
  eglTerminate(display_);
  gladLoaderUnloadEGL();
}

}  // namespace marionette::bench
