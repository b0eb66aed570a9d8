// The floor grid drawn once into an image and copied into the frame while the camera stays
// still. Thin lines are the worst case of a software rasteriser's block rasterisation (Mesa
// llvmpipe shades whole 4 × 4 blocks for one-pixel lines: the 202 grid lines cost about as much
// as filling the view), and during playback the camera rarely moves. The grid then lies under
// everything (it hides no part of the mesh), as Blender's floor overlay does.
// Needs a current OpenGL 3.3 core context.
#pragma once

#include <glad/gl.h>

#include <Eigen/Core>

#include "app/render/colored_geometry.h"
#include "app/render/gl_program.h"

namespace marionette::render {

class GridImage {
 public:
  GridImage() = default;
  ~GridImage();
  GridImage(const GridImage&) = delete;
  GridImage& operator=(const GridImage&) = delete;

  // Fills the area at (x, y) (lower-left, pixels) of size width × height of the framebuffer
  // `target` with `background` and `grid` (drawn by `lines` under `view_projection`), redrawing
  // the image only when one of these changed since the last call; only the pixels of the
  // rectangle (sx, sy, sw, sh) inside the area. Leaves `target` bound, the viewport on the area
  // and the scissor test on the rectangle; the depth buffer is not touched.
  void Draw(const GlProgram& lines, const ColoredGeometry& grid,
            const Eigen::Matrix4f& view_projection, const Color& background, GLuint target, int x,
            int y, int width, int height, int sx, int sy, int sw, int sh);
  void Draw(const GlProgram& lines, const ColoredGeometry& grid,
            const Eigen::Matrix4f& view_projection, const Color& background, GLuint target, int x,
            int y, int width, int height) {
    Draw(lines, grid, view_projection, background, target, x, y, width, height, x, y, width,
         height);
  }

  // How many times the image was drawn (tests and the benchmark's report).
  int redraws() const { return redraws_; }

 private:
  void Resize(int width, int height);
  void Redraw(const GlProgram& lines, const ColoredGeometry& grid, const Color& background);

  GLuint framebuffer_ = 0, color_ = 0;
  int width_ = 0, height_ = 0;
  Eigen::Matrix4f view_projection_ = Eigen::Matrix4f::Zero();
  Color background_ = Color::Constant(-1.0F);
  int redraws_ = 0;
};

}  // namespace marionette::render
