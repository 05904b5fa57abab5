#version 330 core
flat in vec2 v_sa;
flat in vec2 v_sb;
flat in float v_half_width;
in vec4 v_color;
uniform float u_alpha_scale;  // < 1 for the dimmed pass that shows occluded parts
out vec4 frag_color;

float segment_distance(vec2 p, vec2 a, vec2 b) {
  vec2 ab = b - a;
  float t = clamp(dot(p - a, ab) / max(dot(ab, ab), 1e-8), 0.0, 1.0);
  return length(p - (a + t * ab));
}

void main() {
  float d = segment_distance(gl_FragCoord.xy, v_sa, v_sb);
  float coverage = clamp(v_half_width + 0.5 - d, 0.0, 1.0);
  if (coverage <= 0.0) discard;
  frag_color = vec4(v_color.rgb, v_color.a * coverage * u_alpha_scale);
}
