#version 330 core
// Expands a segment into a screen-space rectangle, one pixel wider than the line on every side
// (also past the ends, for round caps), so the fragment shader can antialias by distance.
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;
uniform vec2 u_viewport;  // pixels
in vec4 v_color[];
in float v_width[];
out vec4 g_color;
out vec2 g_pixel;                 // this fragment, in viewport pixels
flat out vec2 g_p0, g_p1;         // segment ends, in viewport pixels
flat out float g_half_width;
void main() {
  vec4 c0 = gl_in[0].gl_Position, c1 = gl_in[1].gl_Position;
  vec2 p0 = (c0.xy / c0.w * 0.5 + 0.5) * u_viewport;
  vec2 p1 = (c1.xy / c1.w * 0.5 + 0.5) * u_viewport;
  vec2 d = p1 - p0;
  float len = length(d);
  d = len > 1e-4 ? d / len : vec2(1.0, 0.0);
  vec2 n = vec2(-d.y, d.x);
  float hw = 0.5 * max(v_width[0], v_width[1]);
  float e = hw + 1.0;
  vec2 corners[4] = vec2[4](p0 - d * e - n * e, p0 - d * e + n * e, p1 + d * e - n * e, p1 + d * e + n * e);
  for (int i = 0; i < 4; ++i) {
    vec4 c = i < 2 ? c0 : c1;
    vec2 ndc = corners[i] / u_viewport * 2.0 - 1.0;
    gl_Position = vec4(ndc * c.w, c.z, c.w);
    g_color = i < 2 ? v_color[0] : v_color[1];
    g_pixel = corners[i];
    g_p0 = p0;
    g_p1 = p1;
    g_half_width = hw;
    EmitVertex();
  }
  EndPrimitive();
}
