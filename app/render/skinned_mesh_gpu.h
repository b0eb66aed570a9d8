// A skinned mesh on the GPU: its rest-space vertex attributes, every skin weight (compressed
// rows in a texture buffer) and the bones' matrices and dual quaternions in texture buffers, laid
// out as core/skinning/shader_abi.h says, for shaders/skin.vert to deform every frame by LBS or
// DQS. Needs a current OpenGL 3.3 core context.
#pragma once

#include <glad/gl.h>

#include <functional>
#include <string>
#include <vector>

#include "core/base/math_types.h"
#include "core/geometry/closed_surface_facing.h"
#include "core/rig/mesh.h"
#include "core/rig/skin_weights.h"
#include "core/skinning/skinning_method.h"

namespace marionette::render {

class SkinnedMeshGpu {
 public:
  // Uploads `mesh` (positions, normals, texture coordinates, triangles ordered by material; float
  // on the GPU) and `weights` (#V entries,
  // or empty: every vertex stays at rest) for a skeleton of `bone_count` bones.
  // `attribute_influences`: false keeps a mesh with few influences in the buffer path too (tests
  // check the two paths agree).
  SkinnedMeshGpu(const rig::Mesh& mesh, const rig::SkinWeights& weights, int bone_count,
                 bool attribute_influences = true);
  ~SkinnedMeshGpu();
  SkinnedMeshGpu(const SkinnedMeshGpu&) = delete;
  SkinnedMeshGpu& operator=(const SkinnedMeshGpu&) = delete;

  // The bone matrices T_i (rest -> posed space), #bones of them, as float rows in the buffer,
  // and their unit dual quaternions (zeros for a T_i that is not rigid). The buffers are written
  // only when these differ from what they hold (the wireframe pass draws the pose just drawn).
  void SetBoneTransforms(const AffineList& transforms);
  // How many times SetBoneTransforms wrote the buffers.
  int bone_uploads() const { return bone_uploads_; }

  // The defines a program of shaders/skin.vert is built with (BuildProgram) to skin by `method`.
  static std::string ProgramDefines(skinning::SkinningMethod method);

  // Sets the skinning uniforms of `program` (bound) for this mesh: its three texture-buffer
  // samplers to the units Bind uses, and u_fixed_influences.
  void SetUniforms(GLuint program) const;

  // Whether the influences ride in the vertex attributes (every vertex has at most
  // shader_abi::kMaxAttributeInfluences) rather than only in the influence buffer.
  bool fixed_influences() const { return fixed_influences_; }

  // Binds the vertex array and the three texture buffers (units of shader_abi); the caller has
  // the program bound with SetUniforms.
  void Bind() const;
  // Draws the triangles (after Bind); those facing away from the eye are skipped when the rest
  // mesh is a closed surface (geometry::ClosedSurfaceFacing), where they can never show, and no
  // bone transform mirrors (a negative determinant turns its triangles' winding over). The
  // triangles go material by material (Mesh::triangle_materials; −1 for none), and
  // `use_material`, when set, is called before each material's (to bind its texture).
  void DrawTriangles(const std::function<void(int material)>& use_material = nullptr) const;
  // The materials the mesh's triangles use, in drawing order.
  int material_count() const { return static_cast<int>(parts_.size()); }
  // Draws the triangles in parts of `triangles` each, flushed one by one (0: one draw call). A
  // software rasteriser (Mesa llvmpipe) then rasterises each part on its threads while this thread
  // shades the next part's vertices, instead of after all of them (docs/PERFORMANCE.md).
  void set_flush_interval(int triangles) { flush_interval_ = triangles; }
  bool culls_back_faces() const {
    return facing_ != geometry::SurfaceFacing::kUnknown && !mirrored_;
  }
  // Runs the vertices through `program` (linked with transform feedback varyings v_position,
  // v_normal, interleaved) with rasterisation off, and reads back the skinned positions and
  // normals (#V by 3 each, posed space). The program must be bound and its uniforms set.
  void Capture(MatX3d* positions, MatX3d* normals) const;

  int vertex_count() const { return vertex_count_; }
  int triangle_count() const { return triangle_count_; }

 private:
  void UploadAttributes(const rig::Mesh& mesh, const rig::SkinWeights& weights);
  // The triangles' order on the GPU (by material, stable) and parts_ from it.
  std::vector<int> MaterialOrder(const rig::Mesh& mesh);

  struct MaterialPart {
    int material;  // index into the rig's materials, −1 for none
    int first;     // first triangle in drawing order
    int count;
  };
  std::vector<MaterialPart> parts_;

  int vertex_count_ = 0;
  int triangle_count_ = 0;
  int flush_interval_ = 0;  // triangles per flushed part; 0: one draw
  int bone_count_ = 0;
  bool fixed_influences_ = true;
  geometry::SurfaceFacing facing_ = geometry::SurfaceFacing::kUnknown;
  bool mirrored_ = false;  // some bone transform of the last SetBoneTransforms has det < 0
  std::vector<float> uploaded_rows_, uploaded_dual_quaternions_;  // what the buffers hold
  int bone_uploads_ = 0;
  GLuint vertex_array_ = 0;
  enum Texture { kBoneTexture = 0, kInfluenceTexture = 1, kDualQuaternionTexture = 2 };
  GLuint float_buffer_ = 0;  // per vertex: position, normal, weights0, weights1, uv (16 floats)
  GLuint range_buffer_ = 0;  // per vertex: influence offset and count, bones0, bones1 (10 ints)
  GLuint index_buffer_ = 0;  // #F × 3 unsigned ints
  // Texture buffer storage and textures: #bones × 3 RGBA32F texels (bone rows), #influences RG32F
  // texels (bone, weight), #bones × 2 RGBA32F texels (dual quaternions).
  GLuint texture_buffers_[3] = {0, 0, 0};
  GLuint textures_[3] = {0, 0, 0};
};

}  // namespace marionette::render
