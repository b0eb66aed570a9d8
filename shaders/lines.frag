in vec4 v_color;
out vec4 f_color;

void main() { f_color = vec4(pow(v_color.rgb, vec3(1.0 / 2.2)), v_color.a); }
