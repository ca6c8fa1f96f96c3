#version 330 core
// One screen-aligned square per marker, a pixel larger than the disc for the antialiased edge.
layout(points) in;
layout(triangle_strip, max_vertices = 4) out;
uniform vec2 u_viewport;
in vec4 v_color[];
in vec4 v_outline[];
in float v_size[];
out vec2 g_offset;  // pixels from the centre
flat out vec4 g_color;
flat out vec4 g_outline;
flat out float g_radius;
void main() {
  vec4 c = gl_in[0].gl_Position;
  float r = 0.5 * v_size[0];
  float e = r + 1.0;
  vec2 offsets[4] = vec2[4](vec2(-e, -e), vec2(-e, e), vec2(e, -e), vec2(e, e));
  for (int i = 0; i < 4; ++i) {
    gl_Position = vec4(c.xy + offsets[i] / u_viewport * 2.0 * c.w, c.z, c.w);
    g_offset = offsets[i];
    g_color = v_color[0];
    g_outline = v_outline[0];
    g_radius = r;
    EmitVertex();
  }
  EndPrimitive();
}
