// Linear blend skinning on the GPU (DESIGN §2 and §4): M = Σ w_k T_bone(k) over up to 8
// influences, position = M · rest position, normal = normalise(M₃ₓ₃ · rest normal). A vertex
// whose weights are all 0 keeps its rest position and normal, as the CPU reference does.
// Also passes the weight of u_heat_bone for the weight heat map view.

layout(location = MARIONETTE_POSITION_LOCATION) in vec3 a_position;  // rest space, metres
layout(location = MARIONETTE_NORMAL_LOCATION) in vec3 a_normal;      // rest space, unit
layout(location = MARIONETTE_BONES0_LOCATION) in ivec4 a_bones0;
layout(location = MARIONETTE_BONES1_LOCATION) in ivec4 a_bones1;
layout(location = MARIONETTE_WEIGHTS0_LOCATION) in vec4 a_weights0;
layout(location = MARIONETTE_WEIGHTS1_LOCATION) in vec4 a_weights1;

uniform samplerBuffer u_bone_rows;  // 3 texels per bone: rows of T_i (rest -> posed space)
uniform mat4 u_view_projection;     // posed space -> clip space
uniform int u_heat_bone;            // bone whose weight v_heat carries; -1 for none

out vec3 v_position;  // posed space (captured by transform feedback in tests)
out vec3 v_normal;    // posed space, unit
out float v_heat;     // weight of u_heat_bone, 0..1

void Accumulate(int bone, float weight, inout vec4 r0, inout vec4 r1, inout vec4 r2) {
  int base = bone * MARIONETTE_TEXELS_PER_BONE;
  r0 += weight * texelFetch(u_bone_rows, base);
  r1 += weight * texelFetch(u_bone_rows, base + 1);
  r2 += weight * texelFetch(u_bone_rows, base + 2);
  if (bone == u_heat_bone) v_heat += weight;
}

void main() {
  vec4 r0 = vec4(0.0), r1 = vec4(0.0), r2 = vec4(0.0);
  v_heat = 0.0;
  for (int k = 0; k < 4; ++k) {
    if (a_weights0[k] > 0.0) Accumulate(a_bones0[k], a_weights0[k], r0, r1, r2);
    if (a_weights1[k] > 0.0) Accumulate(a_bones1[k], a_weights1[k], r0, r1, r2);
  }
  if (dot(a_weights0, vec4(1.0)) + dot(a_weights1, vec4(1.0)) <= 0.0) {
    r0 = vec4(1.0, 0.0, 0.0, 0.0);
    r1 = vec4(0.0, 1.0, 0.0, 0.0);
    r2 = vec4(0.0, 0.0, 1.0, 0.0);
  }
  vec4 p = vec4(a_position, 1.0);
  v_position = vec3(dot(r0, p), dot(r1, p), dot(r2, p));
  vec3 n = vec3(dot(r0.xyz, a_normal), dot(r1.xyz, a_normal), dot(r2.xyz, a_normal));
  float length_n = length(n);
  v_normal = length_n > 0.0 ? n / length_n : a_normal;
  gl_Position = u_view_projection * vec4(v_position, 1.0);
}
