#version 330 core
// A disc with a one-pixel outline ring (transparent outline colour: none), antialiased.
in vec2 g_offset;
flat in vec4 g_color;
flat in vec4 g_outline;
flat in float g_radius;
out vec4 frag_color;
void main() {
  float d = length(g_offset);
  float coverage = clamp(g_radius + 0.5 - d, 0.0, 1.0);
  if (coverage <= 0.0) discard;
  float ring = clamp(d - (g_radius - 1.5), 0.0, 1.0) * g_outline.a;
  vec4 c = mix(g_color, vec4(g_outline.rgb, 1.0), ring);
  frag_color = vec4(c.rgb, c.a * coverage);
}
