#include "core/rig/mesh.h"

#include <string>

#include "core/base/error_location.h"

namespace marionette::rig {

MatX3d ComputeVertexNormals(const MatX3d& vertices, const MatX3i& triangles) {
  MatX3d normals = MatX3d::Zero(vertices.rows(), 3);
  for (Eigen::Index f = 0; f < triangles.rows(); ++f) {
    const Vec3 a = vertices.row(triangles(f, 0));
    const Vec3 b = vertices.row(triangles(f, 1));
    const Vec3 c = vertices.row(triangles(f, 2));
    const Vec3 area_normal = (b - a).cross(c - a);  // length = 2 * area
    for (int k = 0; k < 3; ++k) normals.row(triangles(f, k)) += area_normal.transpose();
  }
  for (Eigen::Index v = 0; v < normals.rows(); ++v) {
    const double length = normals.row(v).norm();
    if (length > 0) normals.row(v) /= length;
  }
  return normals;
}

Status ValidateMesh(const Mesh& mesh, std::string_view file) {
  for (Eigen::Index v = 0; v < mesh.vertices.rows(); ++v) {
    if (!mesh.vertices.row(v).allFinite()) {
      return MakeError(file, "vertex " + std::to_string(v), "not a finite number");
    }
  }
  const Eigen::Index n = mesh.vertices.rows();
  if (mesh.uvs.rows() != 0 && mesh.uvs.rows() != n) {
    return MakeError(
        file, "texture coordinates",
        std::to_string(mesh.uvs.rows()) + " rows for " + std::to_string(n) + " vertices");
  }
  if (!mesh.triangle_materials.empty() &&
      mesh.triangle_materials.size() != static_cast<size_t>(mesh.triangles.rows())) {
    return MakeError(file, "triangle materials",
                     std::to_string(mesh.triangle_materials.size()) + " for " +
                         std::to_string(mesh.triangles.rows()) + " triangles");
  }
  for (Eigen::Index f = 0; f < mesh.triangles.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int index = mesh.triangles(f, k);
      if (index < 0 || index >= n) {
        return MakeError(file, "face " + std::to_string(f),
                         "vertex index " + std::to_string(index) + " out of range [0, " +
                             std::to_string(n) + ")");
      }
    }
  }
  return Status::Ok();
}

}  // namespace marionette::rig
