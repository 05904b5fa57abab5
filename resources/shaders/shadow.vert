#version 330 core
// Depth-only pass from the key light.
layout(location = 0) in vec3 a_position_M;
uniform mat4 u_model;
uniform mat4 u_light_view_proj;
void main() { gl_Position = u_light_view_proj * u_model * vec4(a_position_M, 1.0); }
