#include "app/render/skinned_mesh_gpu.h"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <string>
#include <vector>

#include "core/geometry/closed_surface_facing.h"
#include "core/skinning/dual_quaternion.h"
#include "core/skinning/shader_abi.h"

namespace marionette::render {
namespace abi = skinning::shader_abi;
namespace {

constexpr int kFloatsPerVertex = 16;  // position 3, normal 3, attribute-slot weights 8, uv 2
constexpr int kIntsPerVertex = 10;    // influence offset and count, attribute-slot bones 8

const void* Offset(size_t floats) { return reinterpret_cast<const void*>(floats * sizeof(float)); }

void FloatAttribute(GLuint location, int size, size_t offset_floats) {
  glEnableVertexAttribArray(location);
  glVertexAttribPointer(location, size, GL_FLOAT, GL_FALSE, kFloatsPerVertex * sizeof(float),
                        Offset(offset_floats));
}

void IntAttribute(GLuint location, int size, size_t offset_ints) {
  glEnableVertexAttribArray(location);
  glVertexAttribIPointer(location, size, GL_INT, kIntsPerVertex * sizeof(int32_t),
                         reinterpret_cast<const void*>(offset_ints * sizeof(int32_t)));
}

// A texture buffer of `format` over `buffer` holding `bytes` (at least one texel's worth).
void TextureBuffer(GLuint buffer, GLuint texture, GLenum format, size_t bytes, const void* data,
                   GLenum usage) {
  glBindBuffer(GL_TEXTURE_BUFFER, buffer);
  glBufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(std::max<size_t>(bytes, 16)), data,
               usage);
  glBindTexture(GL_TEXTURE_BUFFER, texture);
  glTexBuffer(GL_TEXTURE_BUFFER, format, buffer);
  glBindTexture(GL_TEXTURE_BUFFER, 0);
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
}

// The influences as (bone, weight) float pairs, in SkinWeights' compressed-row order.
std::vector<float> InfluencePairs(const rig::SkinWeights& weights) {
  std::vector<float> pairs(weights.all_bones().size() * 2);
  for (size_t k = 0; k < weights.all_bones().size(); ++k) {
    pairs[2 * k] = static_cast<float>(weights.all_bones()[k]);
    pairs[2 * k + 1] = static_cast<float>(weights.all_weights()[k]);
  }
  return pairs;
}

// T_i's unit dual quaternion (real x, y, z, w, then dual), or zeros when T_i is not rigid.
void PackDualQuaternion(const Affine& transform, float* out) {
  for (int c = 0; c < 8; ++c) out[c] = 0.0F;
  if (!skinning::IsRigid(transform)) return;
  const skinning::DualQuaternion q = skinning::DualQuaternion::FromRigid(transform);
  const Eigen::Vector4d real = q.real.coeffs(), dual = q.dual.coeffs();  // (x, y, z, w)
  for (int c = 0; c < 4; ++c) {
    out[c] = static_cast<float>(real[c]);
    out[4 + c] = static_cast<float>(dual[c]);
  }
}

}  // namespace

SkinnedMeshGpu::SkinnedMeshGpu(const rig::Mesh& mesh, const rig::SkinWeights& weights,
                               int bone_count, bool attribute_influences)
    : vertex_count_(mesh.vertex_count()),
      triangle_count_(mesh.triangle_count()),
      bone_count_(bone_count),
      fixed_influences_(attribute_influences &&
                        weights.max_influences() <= abi::kMaxAttributeInfluences),
      facing_(geometry::ClosedSurfaceFacing(mesh.vertices, mesh.triangles)) {
  glGenVertexArrays(1, &vertex_array_);
  glGenBuffers(1, &float_buffer_);
  glGenBuffers(1, &range_buffer_);
  glGenBuffers(1, &index_buffer_);
  glGenBuffers(3, texture_buffers_);
  glGenTextures(3, textures_);
  UploadAttributes(mesh, weights);
  const std::vector<float> pairs = InfluencePairs(weights);
  TextureBuffer(texture_buffers_[kInfluenceTexture], textures_[kInfluenceTexture], GL_RG32F,
                pairs.size() * sizeof(float), pairs.data(), GL_STATIC_DRAW);
  const size_t bones = static_cast<size_t>(std::max(bone_count, 1));
  TextureBuffer(texture_buffers_[kBoneTexture], textures_[kBoneTexture], GL_RGBA32F,
                bones * abi::kTexelsPerBone * 4 * sizeof(float), nullptr, GL_DYNAMIC_DRAW);
  TextureBuffer(texture_buffers_[kDualQuaternionTexture], textures_[kDualQuaternionTexture],
                GL_RGBA32F, bones * abi::kTexelsPerDualQuaternion * 4 * sizeof(float), nullptr,
                GL_DYNAMIC_DRAW);
  SetBoneTransforms(AffineList(static_cast<size_t>(bone_count), Affine::Identity()));
}

SkinnedMeshGpu::~SkinnedMeshGpu() {
  glDeleteTextures(3, textures_);
  glDeleteBuffers(3, texture_buffers_);
  const GLuint buffers[] = {float_buffer_, range_buffer_, index_buffer_};
  glDeleteBuffers(3, buffers);
  glDeleteVertexArrays(1, &vertex_array_);
}

std::vector<int> SkinnedMeshGpu::MaterialOrder(const rig::Mesh& mesh) {
  std::vector<int> order(static_cast<size_t>(triangle_count_));
  std::iota(order.begin(), order.end(), 0);
  const std::vector<int>& materials = mesh.triangle_materials;
  const bool has_materials = materials.size() == order.size();
  const auto material = [&](int f) {
    return has_materials ? materials[static_cast<size_t>(f)] : -1;
  };
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return material(a) < material(b); });
  parts_.clear();
  for (int i = 0; i < triangle_count_; ++i) {
    const int m = material(order[static_cast<size_t>(i)]);
    if (parts_.empty() || parts_.back().material != m) parts_.push_back({m, i, 0});
    ++parts_.back().count;
  }
  return order;
}

void SkinnedMeshGpu::UploadAttributes(const rig::Mesh& mesh, const rig::SkinWeights& weights) {
  const size_t n = static_cast<size_t>(vertex_count_);
  std::vector<float> floats(n * kFloatsPerVertex, 0.0F);
  std::vector<int32_t> ranges(n * kIntsPerVertex, 0);  // per vertex: offset, count, 8 bones
  const bool has_normals = mesh.normals.rows() == mesh.vertices.rows();
  const bool has_uvs = mesh.uvs.rows() == mesh.vertices.rows();
  for (size_t v = 0; v < n; ++v) {
    float* f = &floats[v * kFloatsPerVertex];
    for (int c = 0; c < 3; ++c) {
      f[c] = static_cast<float>(mesh.vertices(static_cast<Eigen::Index>(v), c));
      f[3 + c] =
          has_normals ? static_cast<float>(mesh.normals(static_cast<Eigen::Index>(v), c)) : 0.0F;
    }
    if (has_uvs) {
      f[14] = static_cast<float>(mesh.uvs(static_cast<Eigen::Index>(v), 0));
      f[15] = static_cast<float>(mesh.uvs(static_cast<Eigen::Index>(v), 1));
    }
    if (weights.empty()) continue;
    int32_t* r = &ranges[v * kIntsPerVertex];
    r[0] = weights.offsets()[v];
    r[1] = weights.influence_count(static_cast<int>(v));
    for (int k = 0; fixed_influences_ && k < r[1]; ++k) {  // the attribute slots
      r[2 + k] = weights.bones(static_cast<int>(v))[static_cast<size_t>(k)];
      f[6 + k] = static_cast<float>(weights.weights(static_cast<int>(v))[static_cast<size_t>(k)]);
    }
  }
  const std::vector<int> order = MaterialOrder(mesh);
  std::vector<uint32_t> indices;
  indices.reserve(static_cast<size_t>(triangle_count_) * 3);
  for (int f : order) {
    for (int k = 0; k < 3; ++k) indices.push_back(static_cast<uint32_t>(mesh.triangles(f, k)));
  }
  glBindVertexArray(vertex_array_);
  glBindBuffer(GL_ARRAY_BUFFER, float_buffer_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(floats.size() * sizeof(float)),
               floats.data(), GL_STATIC_DRAW);
  FloatAttribute(abi::kPositionLocation, 3, 0);
  FloatAttribute(abi::kNormalLocation, 3, 3);
  FloatAttribute(abi::kWeights0Location, 4, 6);
  FloatAttribute(abi::kWeights1Location, 4, 10);
  FloatAttribute(abi::kUvLocation, 2, 14);
  glBindBuffer(GL_ARRAY_BUFFER, range_buffer_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(ranges.size() * sizeof(int32_t)),
               ranges.data(), GL_STATIC_DRAW);
  IntAttribute(abi::kInfluencesLocation, 2, 0);
  IntAttribute(abi::kBones0Location, 4, 2);
  IntAttribute(abi::kBones1Location, 4, 6);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, index_buffer_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(uint32_t)),
               indices.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void SkinnedMeshGpu::SetBoneTransforms(const AffineList& transforms) {
  const size_t bones = static_cast<size_t>(bone_count_);
  mirrored_ = std::any_of(transforms.begin(), transforms.end(),
                          [](const Affine& t) { return t.linear().determinant() < 0; });
  std::vector<float> rows(bones * abi::kTexelsPerBone * 4, 0.0F);
  std::vector<float> dual_quaternions(bones * abi::kTexelsPerDualQuaternion * 4, 0.0F);
  for (size_t b = 0; b < bones && b < transforms.size(); ++b) {
    const Eigen::Matrix4d& m = transforms[b].matrix();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c)
        rows[(b * 3 + static_cast<size_t>(r)) * 4 + static_cast<size_t>(c)] =
            static_cast<float>(m(r, c));
    }
    PackDualQuaternion(transforms[b], &dual_quaternions[b * 8]);
  }
  if (rows == uploaded_rows_ && dual_quaternions == uploaded_dual_quaternions_) return;
  ++bone_uploads_;
  glBindBuffer(GL_TEXTURE_BUFFER, texture_buffers_[kBoneTexture]);
  glBufferSubData(GL_TEXTURE_BUFFER, 0, static_cast<GLsizeiptr>(rows.size() * sizeof(float)),
                  rows.data());
  glBindBuffer(GL_TEXTURE_BUFFER, texture_buffers_[kDualQuaternionTexture]);
  glBufferSubData(GL_TEXTURE_BUFFER, 0,
                  static_cast<GLsizeiptr>(dual_quaternions.size() * sizeof(float)),
                  dual_quaternions.data());
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
  uploaded_rows_ = std::move(rows);
  uploaded_dual_quaternions_ = std::move(dual_quaternions);
}

std::string SkinnedMeshGpu::ProgramDefines(skinning::SkinningMethod method) {
  const int value = method == skinning::SkinningMethod::kDualQuaternion
                        ? abi::kDualQuaternionSkinning
                        : abi::kLinearBlendSkinning;
  return "#define MARIONETTE_SKINNING " + std::to_string(value) + "\n";
}

void SkinnedMeshGpu::SetUniforms(GLuint program) const {
  glUniform1i(glGetUniformLocation(program, "u_fixed_influences"), fixed_influences_ ? 1 : 0);
  glUniform1i(glGetUniformLocation(program, "u_bone_rows"), abi::kBoneTextureUnit);
  glUniform1i(glGetUniformLocation(program, "u_influences"), abi::kInfluenceTextureUnit);
  glUniform1i(glGetUniformLocation(program, "u_bone_dual_quaternions"),
              abi::kDualQuaternionTextureUnit);
}

void SkinnedMeshGpu::Bind() const {
  glBindVertexArray(vertex_array_);
  glActiveTexture(GL_TEXTURE0 + abi::kBoneTextureUnit);
  glBindTexture(GL_TEXTURE_BUFFER, textures_[kBoneTexture]);
  glActiveTexture(GL_TEXTURE0 + abi::kInfluenceTextureUnit);
  glBindTexture(GL_TEXTURE_BUFFER, textures_[kInfluenceTexture]);
  glActiveTexture(GL_TEXTURE0 + abi::kDualQuaternionTextureUnit);
  glBindTexture(GL_TEXTURE_BUFFER, textures_[kDualQuaternionTexture]);
  glActiveTexture(GL_TEXTURE0);
}

void SkinnedMeshGpu::DrawTriangles(const std::function<void(int material)>& use_material) const {
  // Skinning keeps the rest mesh's topology, so a closed rest surface stays closed when posed.
  if (culls_back_faces()) {
    glEnable(GL_CULL_FACE);
    glFrontFace(facing_ == geometry::SurfaceFacing::kCounterClockwise ? GL_CCW : GL_CW);
    glCullFace(GL_BACK);
  }
  const int part = flush_interval_ > 0 ? flush_interval_ : triangle_count_;
  int drawn = 0;  // triangles drawn since the last flush
  for (const MaterialPart& range : parts_) {
    if (use_material) use_material(range.material);
    for (int first = range.first; first < range.first + range.count;) {
      if (drawn >= part) {
        glFlush();
        drawn = 0;
      }
      const int count = std::min(part - drawn, range.first + range.count - first);
      const uintptr_t offset = static_cast<uintptr_t>(first) * 3 * sizeof(GLuint);  // bytes
      glDrawElements(GL_TRIANGLES, count * 3, GL_UNSIGNED_INT,
                     reinterpret_cast<const void*>(offset));
      first += count;
      drawn += count;
    }
  }
  glDisable(GL_CULL_FACE);
  glFrontFace(GL_CCW);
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
