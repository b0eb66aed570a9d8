// GPU skinning (DESIGN §2 and §4) over every influence of a vertex: its (offset, count) range of
// (bone, weight) pairs in u_influences, or for meshes with at most 8 per vertex the attribute
// slots, each weight as stored (negative ones too).
// Linear blend skinning: M = Σ w_k T_bone(k), position = M · rest position,
// normal = normalise(M₃ₓ₃ · rest normal).
// MARIONETTE_SKINNING (defined when the program is built, SkinnedMeshGpu::ProgramDefines) picks
// the method at compile time, so the LBS program carries no DQS code (measured slower on
// llvmpipe even when a uniform skipped it).
// Dual-quaternion skinning (Kavan et al. 2007): b = Σ w_k s_k q̂_bone(k), each unit dual
// quaternion flipped (s_k = ±1) into the hemisphere of the vertex's first influence, normalised
// by |b₀|, applied to the position, its rotation to the normal. A vertex with an influence on a
// bone that is not rigid (all-zero real part in u_bone_dual_quaternions), or whose blend has no
// rotation left (|b₀| ≤ 1e-6 Σ|w_k|), is skinned by LBS, as the CPU does. A vertex without influences keeps its rest
// position and normal. Also passes the weight of u_heat_bone for the weight heat map view.

layout(location = MARIONETTE_POSITION_LOCATION) in vec3 a_position;  // rest space, metres
layout(location = MARIONETTE_NORMAL_LOCATION) in vec3 a_normal;      // rest space, unit
layout(location = MARIONETTE_INFLUENCES_LOCATION) in ivec2 a_influences;  // (offset, count)
layout(location = MARIONETTE_BONES0_LOCATION) in ivec4 a_bones0;  // u_fixed_influences only
layout(location = MARIONETTE_BONES1_LOCATION) in ivec4 a_bones1;
layout(location = MARIONETTE_WEIGHTS0_LOCATION) in vec4 a_weights0;
layout(location = MARIONETTE_WEIGHTS1_LOCATION) in vec4 a_weights1;
layout(location = MARIONETTE_UV_LOCATION) in vec2 a_uv;  // texture coordinates, glTF's

uniform samplerBuffer u_bone_rows;              // 3 texels per bone: rows of T_i (rest -> posed)
uniform samplerBuffer u_influences;             // 1 texel per influence: (bone, weight)
uniform samplerBuffer u_bone_dual_quaternions;  // 2 texels per bone: real, dual parts of T_i
uniform mat4 u_view_projection;                 // posed space -> clip space
uniform int u_heat_bone;                        // bone whose weight v_heat carries; -1 for none
uniform bool u_fixed_influences;  // the influences are in the attribute slots (≤ 8 per vertex)

out vec3 v_position;  // posed space (captured by transform feedback in tests)
out vec3 v_normal;    // posed space, unit
out float v_heat;     // weight of u_heat_bone, 0..1
out vec2 v_uv;        // a_uv, for the base colour texture

// Influence k of the buffer path: (bone index, weight).
vec2 Influence(int k) { return texelFetch(u_influences, a_influences.x + k).xy; }

// LBS: the rows of M = Σ w_k T_k, one influence at a time.
struct Rows {
  vec4 r0, r1, r2;
};

void AddMatrix(int bone, float weight, inout Rows m) {
  int base = bone * MARIONETTE_TEXELS_PER_BONE;
  m.r0 += weight * texelFetch(u_bone_rows, base);
  m.r1 += weight * texelFetch(u_bone_rows, base + 1);
  m.r2 += weight * texelFetch(u_bone_rows, base + 2);
}

// Linear blend skinning of the rest position and normal. The attribute path runs a fixed 4 × 2
// slots (unrolled, constant indices); empty slots have weight 0.
void BlendMatrices(out vec3 position, out vec3 normal) {
  Rows m = Rows(vec4(0.0), vec4(0.0), vec4(0.0));
  if (u_fixed_influences) {
    for (int k = 0; k < 4; ++k) {
      AddMatrix(a_bones0[k], a_weights0[k], m);
      AddMatrix(a_bones1[k], a_weights1[k], m);
    }
  } else {
    for (int k = 0; k < a_influences.y; ++k) {
      vec2 influence = Influence(k);
      AddMatrix(int(influence.x), influence.y, m);
    }
  }
  vec4 p = vec4(a_position, 1.0);
  position = vec3(dot(m.r0, p), dot(m.r1, p), dot(m.r2, p));
  normal = vec3(dot(m.r0.xyz, a_normal), dot(m.r1.xyz, a_normal), dot(m.r2.xyz, a_normal));
}

#ifndef MARIONETTE_SKINNING
#define MARIONETTE_SKINNING MARIONETTE_LINEAR_BLEND_SKINNING
#endif

#if MARIONETTE_SKINNING == MARIONETTE_DUAL_QUATERNION_SKINNING
// DQS: the blend b = Σ w_k s_k q̂_k so far, the first influence's real part, Σ |w_k|, and
// whether every influence so far is rigid.
struct Blend {
  vec4 real, dual, first;
  float total;
  bool rigid;
};

void AddDualQuaternion(int bone, float weight, inout Blend b) {
  if (weight == 0.0) return;  // an empty attribute slot
  int base = bone * MARIONETTE_TEXELS_PER_DUAL_QUATERNION;
  vec4 q0 = texelFetch(u_bone_dual_quaternions, base);
  vec4 qe = texelFetch(u_bone_dual_quaternions, base + 1);
  if (q0 == vec4(0.0)) b.rigid = false;
  if (b.total == 0.0) b.first = q0;
  float w = dot(q0, b.first) < 0.0 ? -weight : weight;
  b.real += w * q0;
  b.dual += w * qe;
  b.total += abs(weight);
}

// Dual-quaternion skinning; false when some influence is not rigid or the blend degenerates.
bool BlendDualQuaternions(out vec3 position, out vec3 normal) {
  Blend b = Blend(vec4(0.0), vec4(0.0), vec4(0.0), 0.0, true);
  if (u_fixed_influences) {
    for (int k = 0; k < 4; ++k) AddDualQuaternion(a_bones0[k], a_weights0[k], b);
    for (int k = 0; k < 4; ++k) AddDualQuaternion(a_bones1[k], a_weights1[k], b);
  } else {
    for (int k = 0; k < a_influences.y; ++k) {
      vec2 influence = Influence(k);
      AddDualQuaternion(int(influence.x), influence.y, b);
    }
  }
  float length_real = length(b.real);
  if (!b.rigid || length_real <= 1e-6 * b.total) return false;
  vec4 real = b.real / length_real, dual = b.dual / length_real;
  vec3 t = 2.0 * (real.w * dual.xyz - dual.w * real.xyz + cross(real.xyz, dual.xyz));
  position = a_position + 2.0 * cross(real.xyz, cross(real.xyz, a_position) + real.w * a_position) + t;
  normal = a_normal + 2.0 * cross(real.xyz, cross(real.xyz, a_normal) + real.w * a_normal);
  return true;
}
#endif

void main() {
  v_uv = a_uv;
  v_heat = 0.0;
  for (int k = 0; u_heat_bone >= 0 && k < a_influences.y; ++k) {  // the heat map only
    vec2 influence = Influence(k);
    if (int(influence.x) == u_heat_bone) v_heat += influence.y;
  }
  vec3 n;
  if (a_influences.y == 0) {
    v_position = a_position;
    n = a_normal;
  } else {
#if MARIONETTE_SKINNING == MARIONETTE_DUAL_QUATERNION_SKINNING
    if (!BlendDualQuaternions(v_position, n)) BlendMatrices(v_position, n);
#else
    BlendMatrices(v_position, n);
#endif
  }
  float length_n = length(n);
  v_normal = length_n > 0.0 ? n / length_n : a_normal;
  gl_Position = u_view_projection * vec4(v_position, 1.0);
}
