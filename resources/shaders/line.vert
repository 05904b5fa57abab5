#version 330 core
// Screen-space wide lines with round caps: every segment is a quad expanded in pixels around
// its projected end points; the fragment shader trims it to a capsule. Works in the core
// profile, where glLineWidth > 1 is not guaranteed. A zero-length segment draws a dot.
layout(location = 0) in vec3 a_a_W;
layout(location = 1) in vec3 a_b_W;
layout(location = 2) in vec2 a_corner;  // x: 0 = end a, 1 = end b; y: -1/+1 side
layout(location = 3) in vec4 a_color;
layout(location = 4) in float a_width_px;

uniform mat4 u_view;
uniform mat4 u_proj;
uniform vec2 u_viewport;
uniform float u_near;
uniform float u_depth_bias;  // NDC units pulled towards the viewer, so lines on surfaces show

flat out vec2 v_sa;
flat out vec2 v_sb;
flat out float v_half_width;
out vec4 v_color;

// Moves p along the segment to the near plane if it lies behind it (view space, -z forward).
vec3 clip_to_near(vec3 p, vec3 q) {
  float z_near = -u_near * 1.001;
  if (p.z <= z_near) return p;
  float t = (z_near - p.z) / (q.z - p.z);
  return p + t * (q - p);
}

vec2 to_pixels(vec4 clip) { return (clip.xy / clip.w * 0.5 + 0.5) * u_viewport; }

void main() {
  vec3 va = (u_view * vec4(a_a_W, 1.0)).xyz;
  vec3 vb = (u_view * vec4(a_b_W, 1.0)).xyz;
  v_color = a_color;
  v_half_width = 0.5 * a_width_px;
  if (va.z > -u_near && vb.z > -u_near) {  // entirely behind the eye
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
    v_sa = v_sb = vec2(-1e6);
    return;
  }
  vec4 pa = u_proj * vec4(clip_to_near(va, vb), 1.0);
  vec4 pb = u_proj * vec4(clip_to_near(vb, va), 1.0);
  vec2 sa = to_pixels(pa);
  vec2 sb = to_pixels(pb);
  v_sa = sa;
  v_sb = sb;
  vec2 d = sb - sa;
  float len = length(d);
  vec2 dir = len > 1e-4 ? d / len : vec2(1.0, 0.0);
  vec2 nrm = vec2(-dir.y, dir.x);
  float extent = v_half_width + 1.0;  // one pixel of margin for the anti-aliased edge
  bool at_a = a_corner.x < 0.5;
  vec4 pe = at_a ? pa : pb;
  vec2 s = (at_a ? sa - dir * extent : sb + dir * extent) + nrm * a_corner.y * extent;
  vec2 ndc = s / u_viewport * 2.0 - 1.0;
  float z = pe.z / pe.w - u_depth_bias;
  gl_Position = vec4(ndc * pe.w, z * pe.w, pe.w);
}
