// Eyelashes (docs/SMALL_PARTS.md): dark, slightly specular strands on the lash cards, alpha
// tested with hashed alpha (common_lashes.glsl) so a card never shows as a sheet. Coverage is
// procedural in the cards' strand coordinates, or the alpha of an `albedo` map when the part
// has one. Each strand is shaded as a thin cylinder: its normal turns across the strand from
// the card's normal, diffuse with the soft terminator (1.2.1), specular normalized
// Blinn-Phong with the spec's Fresnel (1.3.1) under the lights and the environment. Lashes are
// opaque where kept and never receive SSAO (the registry's mask).
#include "common_lights.glsl"
#include "common_env.glsl"
#include "common_lashes.glsl"

in vec3 vWorldPos;
in vec3 vNormal;
in vec2 vUv;
in vec4 vTangent;
in vec4 vPartData;

uniform vec3 u_cameraPos;
uniform int u_material;
uniform mat4 u_modelInverse;
uniform vec3 u_albedo;           // eyelashes.diffuse_albedo (material constants)
uniform float u_specularAlbedo;
uniform float u_specularExponent;
uniform float u_ior;
uniform int u_colorMapMask;      // bit 0: an albedo map (rgb colour, a coverage)
layout(binding = ET_TEX_ALBEDO) uniform sampler2D u_albedoMap;

#include "common_surface_out.glsl"

vec3 srgbToLinear(vec3 c) {
  return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(vec3(0.04045), c));
}

float diffuseTerm(float nDotL) {
  return shading.diffuse_model == SHADING_DIFFUSE_MODEL_LAMBERT ? lambert(nDotL) : softTerminator(nDotL);
}

void main() {
  vec3 pObj = (u_modelInverse * vec4(vWorldPos, 1.0)).xyz;
  vec3 v = normalize(u_cameraPos - vWorldPos);
  vec3 nc = normalize(vNormal);
  if (dot(nc, v) < 0.0) nc = -nc;  // a card: either side faces the camera
  // Derivatives first: they are undefined once neighbours of the 2x2 quad have discarded.
  float threshold = lashHashedThreshold(pObj);
  vec4 c = vPartData;
  vec2 footprint = lashFootprint(c);
  mat2 duv = mat2(dFdx(c.xy), dFdy(c.xy));
  vec3 dpx = dFdx(vWorldPos), dpy = dFdy(vWorldPos);
  vec3 albedo = u_albedo;
  vec3 n = nc;
  if ((u_colorMapMask & 1) != 0) {
    vec4 t = texture(u_albedoMap, vUv);
    if (t.a < threshold) discard;
    albedo *= srgbToLinear(t.rgb);
  } else {
    LashSample ls = lashCoverage(c, footprint);
    if (ls.coverage < threshold) discard;
    // The card's directions of increasing x (along the lid, per mm) and y (root to tip, per
    // card height) from the screen derivatives; the strand runs along dP/dy + slope dP/dx.
    vec3 along = vec3(0.0), up = vec3(0.0);
    if (abs(determinant(duv)) > 1e-12) {
      mat2 inv = inverse(duv);
      along = dpx * inv[0][0] + dpy * inv[0][1];
      up = dpx * inv[1][0] + dpy * inv[1][1];
    }
    vec3 side = cross(up + along * ls.slope, nc);
    if (dot(side, side) > 1e-16) {
      float a = ls.across;
      n = normalize(nc * sqrt(max(1.0 - a * a, 0.0)) + normalize(side) * a);
    }
  }

  beginShadows(vWorldPos, nc);
  float k = u_specularExponent, ior = u_ior, specAlbedo = u_specularAlbedo;
  vec3 d = vec3(0.0), s = vec3(0.0);
  if (light0.enabled) { LightSample l = lightSample(0, vWorldPos); d += l.irradiance * albedo * diffuseTerm(dot(n, l.l)); s += l.irradiance * specAlbedo * specularLobe(n, n, l.l, v, k, ior); }
  if (light1.enabled) { LightSample l = lightSample(1, vWorldPos); d += l.irradiance * albedo * diffuseTerm(dot(n, l.l)); s += l.irradiance * specAlbedo * specularLobe(n, n, l.l, v, k, ior); }
  if (light2.enabled) { LightSample l = lightSample(2, vWorldPos); d += l.irradiance * albedo * diffuseTerm(dot(n, l.l)); s += l.irradiance * specAlbedo * specularLobe(n, n, l.l, v, k, ior); }
  if (light3.enabled) { LightSample l = lightSample(3, vWorldPos); d += l.irradiance * albedo * diffuseTerm(dot(n, l.l)); s += l.irradiance * specAlbedo * specularLobe(n, n, l.l, v, k, ior); }
  if (env.enabled) {
    d += albedo * envDiffuse(n);
    s += specAlbedo * envSpecular(reflect(-v, n), k) * fresnelSpec(ior, dot(n, v));
  }
  writeSurface(d, s, n, u_material);
}
