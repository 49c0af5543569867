// Point and directional lights of the look (light0..light3, ET_MAX_LIGHTS).
#include "common_brdf.glsl"
#include "common_shadow.glsl"

struct LightSample {
  vec3 l;          // unit direction towards the light
  vec3 irradiance; // colour * intensity, with 1/d² for point lights
};

LightSample sampleLight(int type, vec3 color, float intensity, vec3 position, vec3 p) {
  LightSample s;
  if (type == LIGHT0_TYPE_POINT) {
    vec3 d = position - p;
    float d2 = max(dot(d, d), 1e-12);
    s.l = d * inversesqrt(d2);
    s.irradiance = color * intensity / d2;
  } else {
    s.l = normalize(position);
    s.irradiance = color * intensity;
  }
  return s;
}

// The members of light group L as sampleLight's arguments.
#define ET_LIGHT_ARGS(L) L.type, L.color, L.intensity, L.position

// Light i (0..ET_MAX_LIGHTS-1) at p, its irradiance times the light's shadow visibility at
// this fragment (beginShadows() in common_shadow.glsl; 1 when not called or unshadowed).
LightSample lightSample(int i, vec3 p) {
  LightSample s;
  if (i == 0) s = sampleLight(ET_LIGHT_ARGS(light0), p);
  else if (i == 1) s = sampleLight(ET_LIGHT_ARGS(light1), p);
  else if (i == 2) s = sampleLight(ET_LIGHT_ARGS(light2), p);
  else s = sampleLight(ET_LIGHT_ARGS(light3), p);
  s.irradiance *= g_visibility[i];
  return s;
}
