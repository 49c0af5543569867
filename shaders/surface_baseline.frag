// The bench's baseline shader (issue 14): what a plain forward renderer pays for the same
// geometry. Lambert plus unnormalized Blinn-Phong (Blinn 1977: (n.h)^k, no energy
// normalization) from the look's lights; no environment, hybrid normals, refraction, shadows
// or textures. Its output is a cost reference, not a look.
#include "common_lights.glsl"
#include "common_surface_out.glsl"

in vec3 vWorldPos;
in vec3 vNormal;
in vec2 vUv;
in vec4 vTangent;

uniform vec3 u_cameraPos;
uniform int u_material;

const vec3 kAlbedo = vec3(0.6);
const float kSpecular = 0.04;
const float kExponent = 64.0;

void blinnPhong(LightSample ls, vec3 n, vec3 v, inout vec3 d, inout vec3 s) {
  float nl = max(dot(n, ls.l), 0.0);
  d += ls.irradiance * kAlbedo * nl / ET_PI;
  s += ls.irradiance * kSpecular * pow(max(dot(n, normalize(ls.l + v)), 0.0), kExponent) * step(0.0, nl);
}

void main() {
  vec3 n = normalize(vNormal);
  vec3 v = normalize(u_cameraPos - vWorldPos);
  if (!gl_FrontFacing) n = -n;
  vec3 d = vec3(0.0), s = vec3(0.0);
  if (light0.enabled) blinnPhong(lightSample(0, vWorldPos), n, v, d, s);
  if (light1.enabled) blinnPhong(lightSample(1, vWorldPos), n, v, d, s);
  if (light2.enabled) blinnPhong(lightSample(2, vWorldPos), n, v, d, s);
  if (light3.enabled) blinnPhong(lightSample(3, vWorldPos), n, v, d, s);
  writeSurface(d, s, n, u_material);
}
