#version 330 core
// Lines: endpoints in the layer's space; the geometry shader widens each segment in pixels.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec4 a_color;
layout(location = 2) in float a_width;
uniform mat4 u_transform;
out vec4 v_color;
out float v_width;
void main() {
  gl_Position = u_transform * vec4(a_position, 1.0);
  v_color = a_color;
  v_width = a_width;
}
