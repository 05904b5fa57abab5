// Shared lighting (prepended to mesh.frag and grid.frag): hemisphere ambient, a headlight at
// the eye so that nothing the operator looks at is ever black, and a shadow-casting key light.
uniform vec3 u_eye_W;
uniform vec3 u_key_dir_W;  // unit vector towards the key light
uniform sampler2DShadow u_shadow_map;
uniform int u_shadows;
uniform vec2 u_shadow_texel;

const vec3 kSkyAmbient = vec3(0.58, 0.61, 0.66);
const vec3 kGroundAmbient = vec3(0.32, 0.30, 0.28);
const float kAmbientWeight = 0.55;
const float kHeadlightWeight = 0.30;
const float kKeyWeight = 0.55;
const float kSpecularWeight = 0.22;
const float kShininess = 48.0;

// Fraction of the key light reaching a point (1 = lit), 3x3 percentage-closer filtering.
float key_visibility(vec4 shadow_coord) {
  if (u_shadows == 0) return 1.0;
  vec3 c = shadow_coord.xyz / shadow_coord.w * 0.5 + 0.5;
  if (c.x <= 0.0 || c.x >= 1.0 || c.y <= 0.0 || c.y >= 1.0 || c.z >= 1.0) return 1.0;
  float sum = 0.0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      sum += texture(u_shadow_map, vec3(c.xy + vec2(dx, dy) * u_shadow_texel, c.z));
  return sum / 9.0;
}

vec3 shade(vec3 base, vec3 n, vec3 p_W, vec4 shadow_coord) {
  vec3 v = normalize(u_eye_W - p_W);
  if (dot(n, v) < 0.0) n = -n;  // two-sided: open meshes and back faces stay lit
  float hemi = 0.5 + 0.5 * n.z;
  vec3 ambient = mix(kGroundAmbient, kSkyAmbient, hemi) * kAmbientWeight;
  float head = max(dot(n, v), 0.0) * kHeadlightWeight;
  float visible = key_visibility(shadow_coord);
  float key = max(dot(n, u_key_dir_W), 0.0) * kKeyWeight * visible;
  vec3 h = normalize(u_key_dir_W + v);
  float spec = pow(max(dot(n, h), 0.0), kShininess) * kSpecularWeight * visible;
  return base * (ambient + head + key) + vec3(spec);
}
