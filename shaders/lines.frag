in vec4 v_color;
out vec4 f_color;

void main() { f_color = vec4(sqrt(v_color.rgb), v_color.a); }  // gamma 2, as surface.frag
