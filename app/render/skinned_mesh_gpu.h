// A skinned mesh on the GPU: its rest-space vertex attributes and skin weights in buffers laid out
// as core/skinning/shader_abi.h says, and the bone matrices in a texture buffer, for
// shaders/skin.vert to deform every frame. Needs a current OpenGL 3.3 core context.
#pragma once

#include <glad/gl.h>

#include "core/base/math_types.h"
#include "core/rig/mesh.h"
#include "core/rig/skin_weights.h"

namespace marionette::render {

class SkinnedMeshGpu {
 public:
  // Uploads `mesh` (positions, normals, triangles; float on the GPU) and `weights` (#V entries,
  // or empty: every vertex stays at rest) for a skeleton of `bone_count` bones.
  SkinnedMeshGpu(const rig::Mesh& mesh, const rig::SkinWeights& weights, int bone_count);
  ~SkinnedMeshGpu();
  SkinnedMeshGpu(const SkinnedMeshGpu&) = delete;
  SkinnedMeshGpu& operator=(const SkinnedMeshGpu&) = delete;

  // The bone matrices T_i (rest -> posed space), #bones of them, as float rows in the buffer.
  void SetBoneTransforms(const AffineList& transforms);

  // Binds the vertex array and the bone texture (unit shader_abi::kBoneTextureUnit); the caller
  // has the program bound with u_bone_rows set to that unit.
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
  GLuint float_buffer_ = 0;    // per vertex: position, normal, weights0, weights1 (14 floats)
  GLuint bone_id_buffer_ = 0;  // per vertex: bones0, bones1 (8 ints)
  GLuint index_buffer_ = 0;    // #F × 3 unsigned ints
  GLuint bone_buffer_ = 0;     // texture buffer storage: #bones × 3 RGBA32F texels
  GLuint bone_texture_ = 0;
};

}  // namespace marionette::render
