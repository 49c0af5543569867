// Point and directional lights of the look (light0..light3, ET_MAX_LIGHTS).
#include "common_brdf.glsl"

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
