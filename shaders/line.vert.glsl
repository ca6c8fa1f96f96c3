#version 330 core
// Lines without a geometry shader: each segment arrives as four corners of a quad, every corner
// carrying both of the segment's ends, and this shader widens the segment in pixels. It is a
// rectangle one pixel wider than the line on every side (also past the ends, for round caps),
// so the fragment shader can antialias by distance. (A geometry shader did the same, but
// llvmpipe runs geometry shaders on the calling thread, several times slower than this.)
layout(location = 0) in vec3 a_p0;
layout(location = 1) in vec3 a_p1;
layout(location = 2) in vec4 a_color;       // of this corner's end
layout(location = 3) in float a_half_width;  // pixels, half the wider end's width
layout(location = 4) in float a_corner;      // 0, 1 at p0; 2, 3 at p1
uniform mat4 u_transform;
uniform vec2 u_viewport;  // pixels
out vec4 g_color;
out vec2 g_pixel;          // this fragment, in viewport pixels
flat out vec2 g_p0, g_p1;  // segment ends, in viewport pixels
flat out float g_half_width;
void main() {
  vec4 c0 = u_transform * vec4(a_p0, 1.0), c1 = u_transform * vec4(a_p1, 1.0);
  vec2 p0 = (c0.xy / c0.w * 0.5 + 0.5) * u_viewport;
  vec2 p1 = (c1.xy / c1.w * 0.5 + 0.5) * u_viewport;
  vec2 d = p1 - p0;
  float len = length(d);
  d = len > 1e-4 ? d / len : vec2(1.0, 0.0);
  vec2 n = vec2(-d.y, d.x);
  float e = a_half_width + 1.0;
  int i = int(a_corner + 0.5);
  vec2 corner = i == 0 ? p0 - d * e - n * e : i == 1 ? p0 - d * e + n * e : i == 2 ? p1 + d * e - n * e : p1 + d * e + n * e;
  vec4 c = i < 2 ? c0 : c1;
  vec2 ndc = corner / u_viewport * 2.0 - 1.0;
  gl_Position = vec4(ndc * c.w, c.z, c.w);
  g_color = a_color;
  g_pixel = corner;
  g_p0 = p0;
  g_p1 = p1;
  g_half_width = a_half_width;
}
