// Shading of the skinned mesh: a key light from the camera's upper left, a hemisphere ambient, and
// optionally the weight heat map (blue = 0 … red = 1) of one bone. The albedo is u_base_color,
// times the material's texture when u_textured (sRGB texels, decoded to linear by the sampler).

in vec3 v_position;  // posed space
in vec3 v_normal;    // posed space
in float v_heat;
in vec2 v_uv;  // glTF texture coordinates: (0, 0) the image's top-left corner

uniform vec3 u_eye;         // camera position, posed space
uniform vec3 u_base_color;  // linear RGB
uniform int u_heat_bone;    // -1: plain shading
uniform float u_alpha;      // 1 opaque; < 1 for onion-skin ghosts
uniform bool u_textured;    // multiply by u_base_color_texture at v_uv
uniform sampler2D u_base_color_texture;  // uploaded top row first, so v_uv samples it as is

out vec4 f_color;

vec3 HeatColor(float w) {
  // The "jet" ramp: dark blue (0), cyan, green (0.5), yellow, dark red (1).
  return clamp(vec3(1.5 - abs(4.0 * w - 3.0), 1.5 - abs(4.0 * w - 2.0), 1.5 - abs(4.0 * w - 1.0)),
               0.0, 1.0);
}

void main() {
  vec3 n = normalize(v_normal);
  vec3 to_eye = normalize(u_eye - v_position);
  if (dot(n, to_eye) < 0.0) n = -n;  // back faces (inside of an open mesh) lit as front
  vec3 key = normalize(to_eye + vec3(-0.3, 0.6, 0.2));
  float diffuse = max(dot(n, key), 0.0);
  float hemisphere = 0.5 + 0.5 * n.y;
  vec3 albedo = u_heat_bone >= 0 ? HeatColor(clamp(v_heat, 0.0, 1.0)) : u_base_color;
  if (u_textured && u_heat_bone < 0) albedo *= texture(u_base_color_texture, v_uv).rgb;
  vec3 color = albedo * (0.25 + 0.2 * hemisphere + 0.65 * diffuse);
  float facing = 1.0 - max(dot(n, to_eye), 0.0);
  float rim = facing * facing * facing * 0.15;
  f_color = vec4(sqrt(color + rim), u_alpha);  // gamma 2 (cheaper than pow on llvmpipe)
}
