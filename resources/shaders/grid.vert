#version 330 core
// The floor: one large quad at height u_floor_z, grid lines computed per fragment.
layout(location = 0) in vec2 a_corner;  // [-1, 1]^2
uniform vec3 u_center_W;
uniform float u_half_size;
uniform float u_floor_z;
uniform mat4 u_view_proj;
uniform mat4 u_light_view_proj;
out vec3 v_position_W;
out vec4 v_shadow_coord;
void main() {
  vec4 p_W = vec4(u_center_W.xy + a_corner * u_half_size, u_floor_z, 1.0);
  v_position_W = p_W.xyz;
  v_shadow_coord = u_light_view_proj * p_W;
  gl_Position = u_view_proj * p_W;
}
