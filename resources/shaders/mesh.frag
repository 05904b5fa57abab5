// #version and lighting.glsl are prepended by the renderer.
in vec3 v_position_W;
in vec3 v_normal_W;
in vec4 v_shadow_coord;

uniform vec4 u_color;
uniform vec3 u_emissive;
uniform int u_ghost;  // 1: translucent preview pose with a rim highlight

out vec4 frag_color;

void main() {
  vec3 n = normalize(v_normal_W);
  vec3 color = shade(u_color.rgb, n, v_position_W, v_shadow_coord) + u_emissive;
  float alpha = u_color.a;
  if (u_ghost != 0) {
    vec3 v = normalize(u_eye_W - v_position_W);
    float rim = pow(1.0 - abs(dot(n, v)), 2.0);
    color = mix(color, vec3(1.0), 0.35 * rim);
    alpha *= 0.35 + 0.65 * rim;
  }
  frag_color = vec4(color, alpha);
}
