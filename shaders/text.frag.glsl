#version 330 core
// The atlas stores coverage in its red channel (ImGui's Alpha8 atlas uploaded as GL_R8).
in vec2 v_uv;
in vec4 v_color;
uniform sampler2D u_atlas;
out vec4 frag_color;
void main() {
  float coverage = texture(u_atlas, v_uv).r;
  if (coverage <= 0.0) discard;
  frag_color = vec4(v_color.rgb, v_color.a * coverage);
}
