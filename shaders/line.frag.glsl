#version 330 core
// Coverage from the distance to the segment: a one-pixel ramp at the edge (antialiasing that
// also works without multisampling) and round caps, so polylines join without gaps.
in vec4 g_color;
in vec2 g_pixel;
flat in vec2 g_p0, g_p1;
flat in float g_half_width;
out vec4 frag_color;
void main() {
  vec2 d = g_p1 - g_p0;
  float t = clamp(dot(g_pixel - g_p0, d) / max(dot(d, d), 1e-8), 0.0, 1.0);
  float dist = length(g_pixel - (g_p0 + t * d));
  float coverage = clamp(g_half_width + 0.5 - dist, 0.0, 1.0);
  if (coverage <= 0.0) discard;
  frag_color = vec4(g_color.rgb, g_color.a * coverage);
}
