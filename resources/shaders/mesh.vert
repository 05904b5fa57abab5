#version 330 core
// Lit triangle meshes. Positions and normals in the mesh frame M; X_WM as u_model.
layout(location = 0) in vec3 a_position_M;
layout(location = 1) in vec3 a_normal_M;

uniform mat4 u_model;          // X_WM
uniform mat3 u_normal_matrix;  // rotation of X_WM (rigid transforms: no inverse-transpose needed)
uniform mat4 u_view_proj;
uniform mat4 u_light_view_proj;

out vec3 v_position_W;
out vec3 v_normal_W;
out vec4 v_shadow_coord;

void main() {
  vec4 p_W = u_model * vec4(a_position_M, 1.0);
  v_position_W = p_W.xyz;
  v_normal_W = u_normal_matrix * a_normal_M;
  v_shadow_coord = u_light_view_proj * p_W;
  gl_Position = u_view_proj * p_W;
}
