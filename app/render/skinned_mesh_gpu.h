// A skinned mesh on the GPU: its rest-space vertex attributes, every skin weight (compressed
// rows in a texture buffer) and the bones' matrices and dual quaternions in texture buffers, laid
// out as core/skinning/shader_abi.h says, for shaders/skin.vert to deform every frame by LBS or
// DQS. Needs a current OpenGL 3.3 core context.
#pragma once

#include <glad/gl.h>

#include "core/base/math_types.h"
#include "core/rig/mesh.h"
#include "core/rig/skin_weights.h"
#include "core/skinning/skinning_method.h"

namespace marionette::render {

class SkinnedMeshGpu {
 public:
  // Uploads `mesh` (positions, normals, triangles; float on the GPU) and `weights` (#V entries,
  // or empty: every vertex stays at rest) for a skeleton of `bone_count` bones.
  SkinnedMeshGpu(const rig::Mesh& mesh, const rig::SkinWeights& weights, int bone_count);
  ~SkinnedMeshGpu();
  SkinnedMeshGpu(const SkinnedMeshGpu&) = delete;
  SkinnedMeshGpu& operator=(const SkinnedMeshGpu&) = delete;

  // The bone matrices T_i (rest -> posed space), #bones of them, as float rows in the buffer,
  // and their unit dual quaternions (zeros for a T_i that is not rigid).
  void SetBoneTransforms(const AffineList& transforms);

  // Sets the skinning uniforms of `program` (bound): its three texture-buffer samplers to the
  // units Bind uses, and u_skinning to `method`.
  static void SetUniforms(GLuint program, skinning::SkinningMethod method);

  // Binds the vertex array and the three texture buffers (units of shader_abi); the caller has
  // the program bound with SetUniforms.
  void Bind() const;
  // Draws the triangles (after Bind).
  void DrawTriangles() const;
  // Runs the vertices through `program` (linked with transform feedback varyings v_position,
  // v_normal, interleaved) with rasterisation off, and reads back the skinned positions and
  // normals (#V by 3 each, posed space). The program must be bound and its uniforms set.
  void Capture(MatX3d* positions, MatX3d* normals) const;

  int vertex_count() const { return vertex_count_; }
  int triangle_count() const { return triangle_count_; }

 private:
  void UploadAttributes(const rig::Mesh& mesh, const rig::SkinWeights& weights);

  int vertex_count_ = 0;
  int triangle_count_ = 0;
  int bone_count_ = 0;
  GLuint vertex_array_ = 0;
  enum Texture { kBoneTexture = 0, kInfluenceTexture = 1, kDualQuaternionTexture = 2 };
  GLuint float_buffer_ = 0;  // per vertex: position, normal (6 floats)
  GLuint range_buffer_ = 0;  // per vertex: offset and count of its influences (2 ints)
  GLuint index_buffer_ = 0;  // #F × 3 unsigned ints
  // Texture buffer storage and textures: #bones × 3 RGBA32F texels (bone rows), #influences RG32F
  // texels (bone, weight), #bones × 2 RGBA32F texels (dual quaternions).
  GLuint texture_buffers_[3] = {0, 0, 0};
  GLuint textures_[3] = {0, 0, 0};
};

}  // namespace marionette::render
