// #version and lighting.glsl are prepended by the renderer.
in vec3 v_position_W;
in vec4 v_shadow_coord;
uniform vec3 u_center_W;
uniform float u_half_size;
uniform float u_minor;  // [m] minor grid spacing
uniform float u_major;  // [m] major grid spacing
uniform vec4 u_floor_color;
uniform vec4 u_minor_color;
uniform vec4 u_major_color;
out vec4 frag_color;

// Anti-aliased coverage of grid lines one pixel wide, independent of distance.
float grid_coverage(vec2 p, float spacing) {
  vec2 q = p / spacing;
  vec2 w = fwidth(q);
  vec2 g = abs(fract(q - 0.5) - 0.5) / max(w, vec2(1e-6));
  return 1.0 - min(min(g.x, g.y), 1.0);
}

float axis_coverage(float coordinate) {
  float w = fwidth(coordinate);
  return 1.0 - min(abs(coordinate) / max(1.5 * w, 1e-6), 1.0);
}

void main() {
  vec2 p = v_position_W.xy;
  vec3 c = shade(u_floor_color.rgb, vec3(0.0, 0.0, 1.0), v_position_W, v_shadow_coord);
  c = mix(c, u_minor_color.rgb, grid_coverage(p, u_minor) * u_minor_color.a);
  c = mix(c, u_major_color.rgb, grid_coverage(p, u_major) * u_major_color.a);
  c = mix(c, vec3(0.80, 0.22, 0.20), axis_coverage(p.y) * 0.8);  // world x axis
  c = mix(c, vec3(0.25, 0.62, 0.25), axis_coverage(p.x) * 0.8);  // world y axis
  float r = length(p - u_center_W.xy) / u_half_size;
  float alpha = 1.0 - smoothstep(0.6, 1.0, r);
  frag_color = vec4(c, alpha);
}
