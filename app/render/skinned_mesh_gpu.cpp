#include "app/render/skinned_mesh_gpu.h"

#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/skinning/shader_abi.h"

namespace marionette::render {
namespace abi = skinning::shader_abi;
namespace {

constexpr int kFloatsPerVertex = 14;  // position 3, normal 3, weights 8
constexpr int kIdsPerVertex = 8;

const void* Offset(size_t floats) { return reinterpret_cast<const void*>(floats * sizeof(float)); }

void FloatAttribute(GLuint location, int size, size_t offset_floats) {
  glEnableVertexAttribArray(location);
  glVertexAttribPointer(location, size, GL_FLOAT, GL_FALSE, kFloatsPerVertex * sizeof(float),
                        Offset(offset_floats));
}

void IntAttribute(GLuint location, size_t offset_ints) {
  glEnableVertexAttribArray(location);
  glVertexAttribIPointer(location, 4, GL_INT, kIdsPerVertex * sizeof(int32_t),
                         reinterpret_cast<const void*>(offset_ints * sizeof(int32_t)));
}

// Per vertex: the weights and bones of its slots, padded to 8 with weight 0 / bone 0.
void PackInfluences(const rig::SkinWeights& weights, int v, float* w, int32_t* ids) {
  for (int k = 0; k < abi::kMaxInfluences; ++k) {
    w[k] = 0.0F;
    ids[k] = 0;
  }
  if (weights.empty()) return;
  const int slots = std::min(weights.influences_per_vertex(), abi::kMaxInfluences);
  for (int k = 0; k < slots; ++k) {
    w[k] = static_cast<float>(weights.weights(v)[static_cast<size_t>(k)]);
    ids[k] = weights.bones(v)[static_cast<size_t>(k)];
  }
}

}  // namespace

SkinnedMeshGpu::SkinnedMeshGpu(const rig::Mesh& mesh, const rig::SkinWeights& weights,
                               int bone_count)
    : vertex_count_(mesh.vertex_count()),
      triangle_count_(mesh.triangle_count()),
      bone_count_(bone_count) {
  glGenVertexArrays(1, &vertex_array_);
  glGenBuffers(1, &float_buffer_);
  glGenBuffers(1, &bone_id_buffer_);
  glGenBuffers(1, &index_buffer_);
  glGenBuffers(1, &bone_buffer_);
  glGenTextures(1, &bone_texture_);
  UploadAttributes(mesh, weights);
  glBindBuffer(GL_TEXTURE_BUFFER, bone_buffer_);
  glBufferData(GL_TEXTURE_BUFFER,
               static_cast<GLsizeiptr>(std::max(bone_count, 1)) * abi::kTexelsPerBone * 4 *
                   static_cast<GLsizeiptr>(sizeof(float)),
               nullptr, GL_DYNAMIC_DRAW);
  glBindTexture(GL_TEXTURE_BUFFER, bone_texture_);
  glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, bone_buffer_);
  glBindTexture(GL_TEXTURE_BUFFER, 0);
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
  SetBoneTransforms(AffineList(static_cast<size_t>(bone_count), Affine::Identity()));
}

SkinnedMeshGpu::~SkinnedMeshGpu() {
  glDeleteTextures(1, &bone_texture_);
  const GLuint buffers[] = {float_buffer_, bone_id_buffer_, index_buffer_, bone_buffer_};
  glDeleteBuffers(4, buffers);
  glDeleteVertexArrays(1, &vertex_array_);
}

void SkinnedMeshGpu::UploadAttributes(const rig::Mesh& mesh, const rig::SkinWeights& weights) {
  const size_t n = static_cast<size_t>(vertex_count_);
  std::vector<float> floats(n * kFloatsPerVertex);
  std::vector<int32_t> ids(n * kIdsPerVertex);
  const bool has_normals = mesh.normals.rows() == mesh.vertices.rows();
  for (size_t v = 0; v < n; ++v) {
    float* f = &floats[v * kFloatsPerVertex];
    for (int c = 0; c < 3; ++c) {
      f[c] = static_cast<float>(mesh.vertices(static_cast<Eigen::Index>(v), c));
      f[3 + c] =
          has_normals ? static_cast<float>(mesh.normals(static_cast<Eigen::Index>(v), c)) : 0.0F;
    }
    PackInfluences(weights, static_cast<int>(v), f + 6, &ids[v * kIdsPerVertex]);
  }
  std::vector<uint32_t> indices(static_cast<size_t>(triangle_count_) * 3);
  for (size_t i = 0; i < indices.size(); ++i) {
    indices[i] = static_cast<uint32_t>(mesh.triangles.data()[i]);
  }
  glBindVertexArray(vertex_array_);
  glBindBuffer(GL_ARRAY_BUFFER, float_buffer_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(floats.size() * sizeof(float)),
               floats.data(), GL_STATIC_DRAW);
  FloatAttribute(abi::kPositionLocation, 3, 0);
  FloatAttribute(abi::kNormalLocation, 3, 3);
  FloatAttribute(abi::kWeights0Location, 4, 6);
  FloatAttribute(abi::kWeights1Location, 4, 10);
  glBindBuffer(GL_ARRAY_BUFFER, bone_id_buffer_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(ids.size() * sizeof(int32_t)), ids.data(),
               GL_STATIC_DRAW);
  IntAttribute(abi::kBones0Location, 0);
  IntAttribute(abi::kBones1Location, 4);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, index_buffer_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(uint32_t)),
               indices.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void SkinnedMeshGpu::SetBoneTransforms(const AffineList& transforms) {
  std::vector<float> rows(static_cast<size_t>(bone_count_) * abi::kTexelsPerBone * 4);
  for (int b = 0; b < bone_count_ && b < static_cast<int>(transforms.size()); ++b) {
    const Eigen::Matrix4d& m = transforms[static_cast<size_t>(b)].matrix();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c) {
        rows[(static_cast<size_t>(b) * 3 + static_cast<size_t>(r)) * 4 + static_cast<size_t>(c)] =
            static_cast<float>(m(r, c));
      }
    }
  }
  glBindBuffer(GL_TEXTURE_BUFFER, bone_buffer_);
  glBufferSubData(GL_TEXTURE_BUFFER, 0, static_cast<GLsizeiptr>(rows.size() * sizeof(float)),
                  rows.data());
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
}

void SkinnedMeshGpu::Bind() const {
  glBindVertexArray(vertex_array_);
  glActiveTexture(GL_TEXTURE0 + abi::kBoneTextureUnit);
  glBindTexture(GL_TEXTURE_BUFFER, bone_texture_);
}

void SkinnedMeshGpu::DrawTriangles() const {
  glDrawElements(GL_TRIANGLES, triangle_count_ * 3, GL_UNSIGNED_INT, nullptr);
}

void SkinnedMeshGpu::Capture(MatX3d* positions, MatX3d* normals) const {
  const size_t n = static_cast<size_t>(vertex_count_);
  GLuint feedback = 0;
  glGenBuffers(1, &feedback);
  glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, feedback);
  glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, static_cast<GLsizeiptr>(n * 6 * sizeof(float)),
               nullptr, GL_STATIC_READ);
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, feedback);
  Bind();
  glEnable(GL_RASTERIZER_DISCARD);
  glBeginTransformFeedback(GL_POINTS);
  glDrawArrays(GL_POINTS, 0, vertex_count_);
  glEndTransformFeedback();
  glDisable(GL_RASTERIZER_DISCARD);
  std::vector<float> out(n * 6);
  glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0,
                     static_cast<GLsizeiptr>(out.size() * sizeof(float)), out.data());
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
  glDeleteBuffers(1, &feedback);
  positions->resize(vertex_count_, 3);
  normals->resize(vertex_count_, 3);
  for (size_t v = 0; v < n; ++v) {
    for (int c = 0; c < 3; ++c) {
      (*positions)(static_cast<Eigen::Index>(v), c) = out[v * 6 + static_cast<size_t>(c)];
      (*normals)(static_cast<Eigen::Index>(v), c) = out[v * 6 + 3 + static_cast<size_t>(c)];
    }
  }
}

}  // namespace marionette::render
