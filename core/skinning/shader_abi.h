// The interface between the CPU and shaders/skin.vert (DESIGN §4): attribute locations, the bone
// matrix layout and the influence count. shaders/skin_abi.glsl mirrors these numbers as #defines;
// a test (tests/core/skinning/shader_abi_test.cpp) checks the two agree.
//
// Vertex attributes (one vertex per mesh vertex, rest space):
//   position  vec3  float, metres
//   normal    vec3  float, unit
//   bones0/1  ivec4 int, bone indices of influences 0–3 and 4–7 (unused slots: bone 0, weight 0)
//   weights0/1 vec4 float, their weights (sum 1, or all 0: the vertex stays at rest)
// Bone matrices: a texture buffer (GL_RGBA32F) with 3 texels per bone, the rows of T_i's top 3x4
// (rest space -> posed space): texel 3i + r = row r of bone i's matrix. One texture buffer serves
// skeletons of any size (no uniform block limit).
#pragma once

namespace marionette::skinning::shader_abi {

inline constexpr int kPositionLocation = 0;
inline constexpr int kNormalLocation = 1;
inline constexpr int kBones0Location = 2;
inline constexpr int kBones1Location = 3;
inline constexpr int kWeights0Location = 4;
inline constexpr int kWeights1Location = 5;
inline constexpr int kMaxInfluences = 8;
inline constexpr int kTexelsPerBone = 3;
inline constexpr int kBoneTextureUnit = 0;  // texture unit of the bone matrix buffer

}  // namespace marionette::skinning::shader_abi
