#include "core/io/ply_writer.h"

#include <bit>
#include <cstdint>
#include <cstring>

#include "core/io/write_file_atomic.h"

namespace marionette::io {
namespace {

static_assert(std::endian::native == std::endian::little,
              "PlyBytes copies values in native byte order, which must be little-endian");

// Appends the bytes of `value` (little-endian on this host) to *out.
template <typename T>
void AppendBytes(T value, std::string* out) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out->append(bytes, sizeof(T));
}

std::string Header(const rig::Mesh& mesh, bool with_normals) {
  std::string header = "ply\nformat binary_little_endian 1.0\nelement vertex " +
                       std::to_string(mesh.vertex_count()) +
                       "\nproperty double x\nproperty double y\nproperty double z\n";
  if (with_normals) header += "property double nx\nproperty double ny\nproperty double nz\n";
  header += "element face " + std::to_string(mesh.triangle_count()) +
            "\nproperty list uchar int vertex_indices\nend_header\n";
  return header;
}

void AppendVertices(const rig::Mesh& mesh, bool with_normals, std::string* out) {
  for (int v = 0; v < mesh.vertex_count(); ++v) {
    for (int k = 0; k < 3; ++k) AppendBytes(mesh.vertices(v, k), out);
    for (int k = 0; k < 3 && with_normals; ++k) AppendBytes(mesh.normals(v, k), out);
  }
}

void AppendFaces(const rig::Mesh& mesh, std::string* out) {
  for (int f = 0; f < mesh.triangle_count(); ++f) {
    AppendBytes(uint8_t{3}, out);
    for (int k = 0; k < 3; ++k) AppendBytes(static_cast<int32_t>(mesh.triangles(f, k)), out);
  }
}

}  // namespace

std::string PlyBytes(const rig::Mesh& mesh) {
  const bool with_normals = mesh.normals.rows() == mesh.vertices.rows();
  std::string bytes = Header(mesh, with_normals);
  const size_t vertex_bytes = (with_normals ? 6 : 3) * sizeof(double);
  const size_t face_bytes = 1 + 3 * sizeof(int32_t);
  bytes.reserve(bytes.size() + static_cast<size_t>(mesh.vertex_count()) * vertex_bytes +
                static_cast<size_t>(mesh.triangle_count()) * face_bytes);
  AppendVertices(mesh, with_normals, &bytes);
  AppendFaces(mesh, &bytes);
  return bytes;
}

Status WritePly(const rig::Mesh& mesh, const std::string& path) {
  return WriteFileAtomic(path, PlyBytes(mesh));
}

}  // namespace marionette::io
