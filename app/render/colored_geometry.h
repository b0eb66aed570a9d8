// Unlit coloured lines and triangles in posed space (grid, bones, IK handles, trails), batched
// on the CPU each frame and drawn with shaders/lines.vert + lines.frag.
#pragma once

#include <glad/gl.h>

#include <Eigen/Geometry>
#include <vector>

#include "core/base/math_types.h"

namespace marionette::render {

using Color = Eigen::Vector4f;  // linear RGBA, 0..1

class ColoredGeometry {
 public:
  ColoredGeometry();
  ~ColoredGeometry();
  ColoredGeometry(const ColoredGeometry&) = delete;
  ColoredGeometry& operator=(const ColoredGeometry&) = delete;

  void Clear();
  void AddLine(const Vec3& a, const Vec3& b, const Color& color);
  void AddTriangle(const Vec3& a, const Vec3& b, const Vec3& c, const Color& color);
  bool empty() const { return lines_.empty() && triangles_.empty(); }
  // The box of every vertex added since Clear (posed space; empty when nothing was).
  Eigen::AlignedBox3d Bounds() const;

  // Draws everything added since Clear with the bound lines program (u_view_projection set).
  void Draw() const;

 private:
  struct Vertex {
    float position[3];
    float color[4];
  };
  static Vertex MakeVertex(const Vec3& p, const Color& color);
  void Upload(const std::vector<Vertex>& vertices, GLenum mode) const;

  GLuint vertex_array_ = 0;
  GLuint buffer_ = 0;
  std::vector<Vertex> lines_;      // pairs
  std::vector<Vertex> triangles_;  // triples
};

}  // namespace marionette::render
