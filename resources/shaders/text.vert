#version 330 core
// Screen-aligned label quads anchored at world points (glyphs and their background boxes).
layout(location = 0) in vec3 a_anchor_W;
layout(location = 1) in vec2 a_offset_px;
layout(location = 2) in vec2 a_uv;  // atlas texel coordinates; negative = solid box
layout(location = 3) in vec4 a_color;
uniform mat4 u_view_proj;
uniform vec2 u_viewport;
out vec2 v_uv;
out vec4 v_color;
void main() {
  vec4 c = u_view_proj * vec4(a_anchor_W, 1.0);
  v_uv = a_uv;
  v_color = a_color;
  if (c.w <= 0.0) {  // anchor behind the eye: no label
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
    return;
  }
  vec2 s = floor((c.xy / c.w * 0.5 + 0.5) * u_viewport) + a_offset_px;  // pixel-snapped: crisp
  gl_Position = vec4(s / u_viewport * 2.0 - 1.0, 0.0, 1.0);
}
