#version 330 core
in vec2 v_uv;
in vec4 v_color;
uniform sampler2D u_atlas;
out vec4 frag_color;
void main() {
  if (v_uv.x < 0.0) {
    frag_color = v_color;
    return;
  }
  float ink = texelFetch(u_atlas, ivec2(v_uv), 0).r;
  if (ink < 0.5) discard;
  frag_color = v_color;
}
