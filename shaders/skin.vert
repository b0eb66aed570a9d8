// GPU skinning (DESIGN §2 and §4) over every influence of a vertex: its (offset, count) range of
// (bone, weight) pairs in u_influences, each weight as stored (negative ones too).
// Linear blend skinning: M = Σ w_k T_bone(k), position = M · rest position,
// normal = normalise(M₃ₓ₃ · rest normal).
// Dual-quaternion skinning (Kavan et al. 2007): b = Σ w_k s_k q̂_bone(k), each unit dual
// quaternion flipped (s_k = ±1) into the hemisphere of the vertex's first influence, normalised
// by |b₀|, applied to the position, its rotation to the normal. A vertex with an influence on a
// bone that is not rigid (all-zero real part in u_bone_dual_quaternions), or whose blend has no
// rotation left (|b₀| ≤ 1e-6 Σ|w_k|), is skinned by LBS, as the CPU does. A vertex without influences keeps its rest
// position and normal. Also passes the weight of u_heat_bone for the weight heat map view.

layout(location = MARIONETTE_POSITION_LOCATION) in vec3 a_position;  // rest space, metres
layout(location = MARIONETTE_NORMAL_LOCATION) in vec3 a_normal;      // rest space, unit
layout(location = MARIONETTE_INFLUENCES_LOCATION) in ivec2 a_influences;  // (offset, count)

uniform samplerBuffer u_bone_rows;              // 3 texels per bone: rows of T_i (rest -> posed)
uniform samplerBuffer u_influences;             // 1 texel per influence: (bone, weight)
uniform samplerBuffer u_bone_dual_quaternions;  // 2 texels per bone: real, dual parts of T_i
uniform mat4 u_view_projection;                 // posed space -> clip space
uniform int u_heat_bone;                        // bone whose weight v_heat carries; -1 for none
uniform int u_skinning;                         // MARIONETTE_*_SKINNING

out vec3 v_position;  // posed space (captured by transform feedback in tests)
out vec3 v_normal;    // posed space, unit
out float v_heat;     // weight of u_heat_bone, 0..1

vec2 Influence(int k) { return texelFetch(u_influences, a_influences.x + k).xy; }

// Linear blend skinning of the rest position p and normal n.
void BlendMatrices(vec4 p, out vec3 position, out vec3 normal) {
  vec4 r0 = vec4(0.0), r1 = vec4(0.0), r2 = vec4(0.0);
  for (int k = 0; k < a_influences.y; ++k) {
    vec2 influence = Influence(k);
    int base = int(influence.x) * MARIONETTE_TEXELS_PER_BONE;
    r0 += influence.y * texelFetch(u_bone_rows, base);
    r1 += influence.y * texelFetch(u_bone_rows, base + 1);
    r2 += influence.y * texelFetch(u_bone_rows, base + 2);
  }
  position = vec3(dot(r0, p), dot(r1, p), dot(r2, p));
  normal = vec3(dot(r0.xyz, a_normal), dot(r1.xyz, a_normal), dot(r2.xyz, a_normal));
}

// Dual-quaternion skinning; false when some influence is not rigid or the blend degenerates.
bool BlendDualQuaternions(out vec3 position, out vec3 normal) {
  vec4 real = vec4(0.0), dual = vec4(0.0), first = vec4(0.0);
  float total = 0.0;  // Σ |w|
  for (int k = 0; k < a_influences.y; ++k) {
    vec2 influence = Influence(k);
    int base = int(influence.x) * MARIONETTE_TEXELS_PER_DUAL_QUATERNION;
    vec4 q0 = texelFetch(u_bone_dual_quaternions, base);
    vec4 qe = texelFetch(u_bone_dual_quaternions, base + 1);
    if (q0 == vec4(0.0)) return false;
    if (k == 0) first = q0;
    float w = dot(q0, first) < 0.0 ? -influence.y : influence.y;
    real += w * q0;
    dual += w * qe;
    total += abs(w);
  }
  float length_real = length(real);
  if (length_real <= 1e-6 * total) return false;
  real /= length_real;
  dual /= length_real;
  vec3 t = 2.0 * (real.w * dual.xyz - dual.w * real.xyz + cross(real.xyz, dual.xyz));
  position = a_position + 2.0 * cross(real.xyz, cross(real.xyz, a_position) + real.w * a_position) + t;
  normal = a_normal + 2.0 * cross(real.xyz, cross(real.xyz, a_normal) + real.w * a_normal);
  return true;
}

void main() {
  v_heat = 0.0;
  for (int k = 0; k < a_influences.y; ++k) {
    vec2 influence = Influence(k);
    if (int(influence.x) == u_heat_bone) v_heat += influence.y;
  }
  vec3 n;
  if (a_influences.y == 0) {
    v_position = a_position;
    n = a_normal;
  } else if (u_skinning != MARIONETTE_DUAL_QUATERNION_SKINNING ||
             !BlendDualQuaternions(v_position, n)) {
    BlendMatrices(vec4(a_position, 1.0), v_position, n);
  }
  float length_n = length(n);
  v_normal = length_n > 0.0 ? n / length_n : a_normal;
  gl_Position = u_view_projection * vec4(v_position, 1.0);
}
