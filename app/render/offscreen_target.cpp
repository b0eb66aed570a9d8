#include "app/render/offscreen_target.h"

#include <algorithm>

namespace marionette::render {
namespace {

constexpr int kSamples = 4;

GLuint Renderbuffer(int samples, GLenum format, int width, int height) {
  GLuint id = 0;
  glGenRenderbuffers(1, &id);
  glBindRenderbuffer(GL_RENDERBUFFER, id);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width, height);
  return id;
}

}  // namespace

OffscreenTarget::OffscreenTarget(int width, int height) : width_(width), height_(height) {
  color_ms_ = Renderbuffer(kSamples, GL_RGBA8, width, height);
  depth_ms_ = Renderbuffer(kSamples, GL_DEPTH_COMPONENT24, width, height);
  color_ = Renderbuffer(0, GL_RGBA8, width, height);
  glGenFramebuffers(1, &multisampled_);
  glBindFramebuffer(GL_FRAMEBUFFER, multisampled_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_ms_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_ms_);
  ok_ = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  glGenFramebuffers(1, &resolved_);
  glBindFramebuffer(GL_FRAMEBUFFER, resolved_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
  ok_ = ok_ && glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
}

OffscreenTarget::~OffscreenTarget() {
  const GLuint framebuffers[] = {multisampled_, resolved_};
  glDeleteFramebuffers(2, framebuffers);
  const GLuint renderbuffers[] = {color_ms_, depth_ms_, color_};
  glDeleteRenderbuffers(3, renderbuffers);
}

void OffscreenTarget::Bind() const { glBindFramebuffer(GL_FRAMEBUFFER, multisampled_); }

std::vector<uint8_t> OffscreenTarget::ReadRgba() const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, multisampled_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolved_);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolved_);
  const size_t row = static_cast<size_t>(width_) * 4;
  std::vector<uint8_t> pixels(row * static_cast<size_t>(height_));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  // OpenGL's row 0 is the bottom; images start at the top.
  for (int y = 0; y < height_ / 2; ++y) {
    std::swap_ranges(pixels.begin() + static_cast<std::ptrdiff_t>(row * y),
                     pixels.begin() + static_cast<std::ptrdiff_t>(row * (y + 1)),
                     pixels.begin() + static_cast<std::ptrdiff_t>(row * (height_ - 1 - y)));
  }
  return pixels;
}

}  // namespace marionette::render
