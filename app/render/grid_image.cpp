#include "app/render/grid_image.h"

namespace marionette::render {

GridImage::~GridImage() {
  glDeleteFramebuffers(1, &framebuffer_);
  glDeleteRenderbuffers(1, &color_);
}

void GridImage::Resize(int width, int height) {
  if (framebuffer_ == 0) {
    glGenFramebuffers(1, &framebuffer_);
    glGenRenderbuffers(1, &color_);
  }
  glBindRenderbuffer(GL_RENDERBUFFER, color_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
  width_ = width;
  height_ = height;
}

void GridImage::Redraw(const GlProgram& lines, const ColoredGeometry& grid,
                       const Color& background) {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glViewport(0, 0, width_, height_);
  glDisable(GL_SCISSOR_TEST);
  glClearColor(background[0], background[1], background[2], 1.0F);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_DEPTH_TEST);
  glUseProgram(lines.id());
  glUniformMatrix4fv(lines.Uniform("u_view_projection"), 1, GL_FALSE, view_projection_.data());
  grid.Draw();
  ++redraws_;
}

void GridImage::Draw(const GlProgram& lines, const ColoredGeometry& grid,
                     const Eigen::Matrix4f& view_projection, const Color& background, GLuint target,
                     int x, int y, int width, int height, int sx, int sy, int sw, int sh) {
  const bool resized = width != width_ || height != height_;
  if (resized) Resize(width, height);
  if (resized || view_projection != view_projection_ || background != background_) {
    view_projection_ = view_projection;
    background_ = background;
    Redraw(lines, grid, background);
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
  glViewport(x, y, width, height);
  glScissor(sx, sy, sw, sh);
  glEnable(GL_SCISSOR_TEST);
  glBlitFramebuffer(sx - x, sy - y, sx - x + sw, sy - y + sh, sx, sy, sx + sw, sy + sh,
                    GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, target);
}

}  // namespace marionette::render
