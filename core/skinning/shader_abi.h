// The interface between the CPU and shaders/skin.vert (DESIGN §4): attribute locations, the
// layouts of the three texture buffers and the skinning methods. shaders/skin_abi.glsl mirrors
// these numbers as #defines; a test (tests/core/skinning/shader_abi_test.cpp) checks the two
// agree.
//
// Vertex attributes (one vertex per mesh vertex, rest space):
//   position   vec3   float, metres
//   normal     vec3   float, unit
//   influences ivec2  int: (offset, count) of the vertex's entries in the influence buffer
//   bones0/1   ivec4  int, weights0/1 vec4 float: the same influences in attribute slots, for
//              meshes with at most kMaxAttributeInfluences per vertex (u_fixed_influences;
//              unused slots bone 0, weight 0), which read no buffer (measured faster,
//              docs/PERFORMANCE.md)
//   uv         vec2   float: texture coordinates, glTF's ((0, 0) the image's top-left corner;
//              zeros when the mesh has none)
// Texture buffers (one serves meshes and skeletons of any size, no uniform block limit):
//   bone rows   GL_RGBA32F, 3 texels per bone: the rows of T_i's top 3x4 (rest space -> posed
//               space), texel 3i + r = row r of bone i's matrix;
//   influences  GL_RG32F, 1 texel per influence: (bone index, weight), the compressed rows of
//               rig::SkinWeights, every stored weight as written (any count, negative ones too);
//   bone dual quaternions  GL_RGBA32F, 2 texels per bone: the unit dual quaternion of T_i, real
//               part (x, y, z, w) then dual part; a bone whose T_i is not rigid (scale or shear)
//               has an all-zero real part, and vertices it influences are skinned by LBS.
// MARIONETTE_SKINNING, defined when a program is built, selects the method at compile time:
// kLinearBlendSkinning or kDualQuaternionSkinning.
#pragma once

namespace marionette::skinning::shader_abi {

inline constexpr int kPositionLocation = 0;
inline constexpr int kNormalLocation = 1;
inline constexpr int kInfluencesLocation = 2;
inline constexpr int kBones0Location = 3;
inline constexpr int kBones1Location = 4;
inline constexpr int kWeights0Location = 5;
inline constexpr int kWeights1Location = 6;
inline constexpr int kUvLocation = 7;
inline constexpr int kMaxAttributeInfluences = 8;
inline constexpr int kTexelsPerBone = 3;
inline constexpr int kTexelsPerDualQuaternion = 2;
inline constexpr int kBoneTextureUnit = 0;            // texture unit of the bone rows
inline constexpr int kInfluenceTextureUnit = 1;       // texture unit of the influences
inline constexpr int kDualQuaternionTextureUnit = 2;  // texture unit of the dual quaternions
inline constexpr int kBaseColorTextureUnit = 3;       // a material's base colour (sampler2D)
inline constexpr int kLinearBlendSkinning = 0;
inline constexpr int kDualQuaternionSkinning = 1;

}  // namespace marionette::skinning::shader_abi
