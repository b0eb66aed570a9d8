#include "app/render/colored_geometry.h"

#include <cstddef>

namespace marionette::render {

ColoredGeometry::ColoredGeometry() {
  glGenVertexArrays(1, &vertex_array_);
  glGenBuffers(1, &buffer_);
  glBindVertexArray(vertex_array_);
  glBindBuffer(GL_ARRAY_BUFFER, buffer_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                        reinterpret_cast<const void*>(offsetof(Vertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                        reinterpret_cast<const void*>(offsetof(Vertex, color)));
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

ColoredGeometry::~ColoredGeometry() {
  glDeleteBuffers(1, &buffer_);
  glDeleteVertexArrays(1, &vertex_array_);
}

void ColoredGeometry::Clear() {
  lines_.clear();
  triangles_.clear();
}

ColoredGeometry::Vertex ColoredGeometry::MakeVertex(const Vec3& p, const Color& color) {
  return Vertex{{static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())},
                {color[0], color[1], color[2], color[3]}};
}

void ColoredGeometry::AddLine(const Vec3& a, const Vec3& b, const Color& color) {
  lines_.push_back(MakeVertex(a, color));
  lines_.push_back(MakeVertex(b, color));
}

void ColoredGeometry::AddTriangle(const Vec3& a, const Vec3& b, const Vec3& c, const Color& color) {
  triangles_.push_back(MakeVertex(a, color));
  triangles_.push_back(MakeVertex(b, color));
  triangles_.push_back(MakeVertex(c, color));
}

void ColoredGeometry::Upload(const std::vector<Vertex>& vertices, GLenum mode) const {
  if (vertices.empty()) return;
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)),
               vertices.data(), GL_STREAM_DRAW);
  glDrawArrays(mode, 0, static_cast<GLsizei>(vertices.size()));
}

void ColoredGeometry::Draw() const {
  glBindVertexArray(vertex_array_);
  glBindBuffer(GL_ARRAY_BUFFER, buffer_);
  Upload(triangles_, GL_TRIANGLES);
  Upload(lines_, GL_LINES);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glBindVertexArray(0);
}

Eigen::AlignedBox3d ColoredGeometry::Bounds() const {
  Eigen::AlignedBox3d box;
  for (const std::vector<Vertex>* list : {&lines_, &triangles_}) {
    for (const Vertex& v : *list) {
      box.extend(Eigen::Vector3d(v.position[0], v.position[1], v.position[2]));
    }
  }
  return box;
}

}  // namespace marionette::render
