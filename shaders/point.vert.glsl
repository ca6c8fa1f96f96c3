#version 330 core
// Round markers: a centre in the layer's space, a diameter in pixels, fill and outline colours.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec4 a_color;
layout(location = 2) in float a_size;
layout(location = 3) in vec4 a_outline;
uniform mat4 u_transform;
out vec4 v_color;
out vec4 v_outline;
out float v_size;
void main() {
  gl_Position = u_transform * vec4(a_position, 1.0);
  v_color = a_color;
  v_outline = a_outline;
  v_size = a_size;
}
