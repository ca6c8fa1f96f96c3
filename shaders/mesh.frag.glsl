#version 330 core
// Ambient + two-sided Lambert + a little Blinn-Phong from one directional light, in world space.
in vec3 v_position;
in vec3 v_normal;
in vec4 v_color;
uniform int u_lit;
uniform vec3 u_light_dir;  // towards the light
uniform vec3 u_eye;
out vec4 frag_color;
void main() {
  if (u_lit == 0 || dot(v_normal, v_normal) < 1e-8) {
    frag_color = v_color;
    return;
  }
  vec3 n = normalize(v_normal);
  vec3 v = normalize(u_eye - v_position);
  if (dot(n, v) < 0.0) n = -n;
  vec3 l = normalize(u_light_dir);
  float diffuse = max(dot(n, l), 0.0);
  float specular = pow(max(dot(n, normalize(l + v)), 0.0), 32.0);
  vec3 c = v_color.rgb * (0.38 + 0.62 * diffuse) + vec3(0.18) * specular;
  frag_color = vec4(c, v_color.a);
}
