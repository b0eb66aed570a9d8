// An offscreen framebuffer to render into without a visible window: 4× multisampled colour
// (RGBA8) and depth, resolved into a plain colour buffer for reading back.
#pragma once

#include <glad/gl.h>

#include <cstdint>
#include <vector>

namespace marionette::render {

class OffscreenTarget {
 public:
  OffscreenTarget(int width, int height);  // pixels; needs a current context
  ~OffscreenTarget();
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;

  // Whether the framebuffers are complete (checked at creation).
  bool ok() const { return ok_; }
  // Binds the multisampled framebuffer for drawing.
  void Bind() const;
  // Resolves the samples and returns width × height RGBA pixels, row 0 at the top.
  std::vector<uint8_t> ReadRgba() const;

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  int width_, height_;
  bool ok_ = false;
  GLuint multisampled_ = 0, resolved_ = 0;          // framebuffers
  GLuint color_ms_ = 0, depth_ms_ = 0, color_ = 0;  // renderbuffers
};

}  // namespace marionette::render
