#version 330 core
// Glyph quads from the font atlas, positioned in the layer's space (pixels for overlays).
layout(location = 0) in vec2 a_position;
layout(location = 1) in vec2 a_uv;
layout(location = 2) in vec4 a_color;
uniform mat4 u_transform;
out vec2 v_uv;
out vec4 v_color;
void main() {
  gl_Position = u_transform * vec4(a_position, 0.0, 1.0);
  v_uv = a_uv;
  v_color = a_color;
}
