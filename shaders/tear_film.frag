// Tear film / lacrimal fluid (spec 1.5's wet eye): a thin layer along the lid margin that
// only reflects: normalized Blinn-Phong with the spec's Fresnel under the lights and the
// environment, added onto the radiance below (no diffuse).
#include "common_lights.glsl"
#include "common_env.glsl"

in vec3 vWorldPos;
in vec3 vNormal;
in vec2 vUv;
in vec4 vTangent;

uniform vec3 u_cameraPos;
layout(location = 0) out vec4 outLinear;
layout(location = 2) out vec4 outSpecular;

void main() {
  vec3 n = normalize(vNormal);
  vec3 v = normalize(u_cameraPos - vWorldPos);
  if (dot(n, v) < 0.0) n = -n;  // thin shell: either side faces the camera
  beginShadows(vWorldPos, n);
  float k = tear_film.specular_exponent, ior = tear_film.ior;
  vec3 s = env.enabled ? envSpecular(reflect(-v, n), k) * fresnelSpec(ior, dot(n, v)) : vec3(0.0);
  if (light0.enabled) { LightSample l = lightSample(0, vWorldPos); s += l.irradiance * specularLobe(n, n, l.l, v, k, ior); }
  if (light1.enabled) { LightSample l = lightSample(1, vWorldPos); s += l.irradiance * specularLobe(n, n, l.l, v, k, ior); }
  if (light2.enabled) { LightSample l = lightSample(2, vWorldPos); s += l.irradiance * specularLobe(n, n, l.l, v, k, ior); }
  if (light3.enabled) { LightSample l = lightSample(3, vWorldPos); s += l.irradiance * specularLobe(n, n, l.l, v, k, ior); }
  s *= tear_film.specular_albedo;
  if (shading.debug_view != SHADING_DEBUG_VIEW_BEAUTY && shading.debug_view != SHADING_DEBUG_VIEW_SPECULAR) s = vec3(0.0);
  outLinear = vec4(s, 0.0);
  outSpecular = vec4(s, 0.0);
}
