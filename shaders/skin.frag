// Skin (spec 1.4): diffuse from hybrid normal maps with the soft terminator (1.2.1-1.2.2),
// specular from the specular normal and albedo maps as a blend of two normalized Blinn-Phong
// lobes with the spec's Fresnel (1.3.1: "a blend of 40 and 100 for skin"; Ghosh et al. 2008),
// environment light on both terms. Never receives SSAO (the registry's mask). The albedo is the
// CPU's skin colour model (render/core/skin_color.h) with face-region variation, or a map.
// CPU twin: shadeSkinPoint (render/core/cpu_reference.h).
#include "common_lights.glsl"
#include "common_env.glsl"
#include "common_hybrid_normals.glsl"

in vec3 vWorldPos;
in vec3 vNormal;
in vec2 vUv;
in vec4 vTangent;

uniform vec3 u_cameraPos;
uniform int u_material;
// From skin.* (render/core/material_constants.h, set per draw by render/gl/pass_surface.cpp).
uniform vec3 u_albedo;
uniform int u_albedoFromModel;      // 1: u_albedo is the colour model's, an albedo map replaces it
uniform float u_specularAlbedo;
uniform float u_specularExponent;   // broad lobe k
uniform float u_specularExponent2;  // sharp lobe k_2
uniform float u_specularMix;        // weight of the sharp lobe
uniform float u_ior;
uniform int u_normalSpace;
// Face regions (skinRegionSlots() of skinRegions()): ellipse (centre, radius) in the layout's
// (u, 1 - v), radius.x < 0 for a slot that is a mirrored pair (evaluated at min(u, 1 - u)); albedo
// tint (rgb) and the normalized radius where the edge's falloff starts (a).
uniform float u_regionStrength;
uniform vec4 u_regionEllipse[ET_SKIN_REGION_SLOTS];
uniform vec4 u_regionTint[ET_SKIN_REGION_SLOTS];
uniform int u_colorMapMask;  // bit 0 albedo (sRGB texels), bit 1 specular albedo (red channel)
layout(binding = ET_TEX_ALBEDO) uniform sampler2D u_albedoMap;
layout(binding = ET_TEX_SPECULAR_ALBEDO) uniform sampler2D u_specularMap;

vec3 srgbToLinear(vec3 c) {
  return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(vec3(0.04045), c));
}

#include "common_surface_out.glsl"

float diffuseTerm(float nDotL) {
  return shading.diffuse_model == SHADING_DIFFUSE_MODEL_LAMBERT ? lambert(nDotL) : softTerminator(nDotL);
}

// Product over regions of mix(1, tint, strength × mask), mask = 1 - smoothstep(inner, 1, r) with r the
// ellipse's normalized radius: flat inside, a soft edge.
vec3 regionTint(vec2 uv) {
  vec3 t = vec3(1.0);
  if (u_regionStrength <= 0.0) return t;
  vec2 p = vec2(uv.x, 1.0 - uv.y);
  vec2 folded = vec2(min(p.x, 1.0 - p.x), p.y);
  for (int i = 0; i < ET_SKIN_REGION_SLOTS; ++i) {
    vec4 e = u_regionEllipse[i];
    vec2 d = ((e.z < 0.0 ? folded : p) - e.xy) / abs(e.zw);
    float m = 1.0 - smoothstep(u_regionTint[i].a, 1.0, length(d));
    t *= max(vec3(0.0), mix(vec3(1.0), u_regionTint[i].rgb, u_regionStrength * m));
  }
  return t;
}

// S / alpha_s of the two-lobe blend: (1 - w) S(k) + w S(k_2).
float skinSpecular(vec3 ns, vec3 ng, vec3 l, vec3 v) {
  return (1.0 - u_specularMix) * specularLobe(ns, ng, l, v, u_specularExponent, u_ior) +
         u_specularMix * specularLobe(ns, ng, l, v, u_specularExponent2, u_ior);
}

void shadeLight(LightSample ls, mat3 nd, vec3 ns, vec3 ng, vec3 v, vec3 albedo, float specAlbedo,
                inout vec3 diffuse, inout vec3 specular) {
  diffuse += ls.irradiance * albedo *
             vec3(diffuseTerm(dot(nd[0], ls.l)), diffuseTerm(dot(nd[1], ls.l)), diffuseTerm(dot(nd[2], ls.l)));
  specular += ls.irradiance * specAlbedo * skinSpecular(ns, ng, ls.l, v);
}

// D = alpha_d E_d(n_d) per channel (1.2.1); S = alpha_s E_k(r) F per lobe (1.3.1).
void shadeEnvironment(mat3 nd, vec3 ns, vec3 v, vec3 albedo, float specAlbedo, inout vec3 diffuse,
                      inout vec3 specular) {
  diffuse += albedo * vec3(envDiffuse(nd[0]).r, envDiffuse(nd[1]).g, envDiffuse(nd[2]).b);
  vec3 r = reflect(-v, ns);
  vec3 e = (1.0 - u_specularMix) * envSpecular(r, u_specularExponent) + u_specularMix * envSpecular(r, u_specularExponent2);
  specular += specAlbedo * e * fresnelSpec(u_ior, dot(ns, v));
}

void main() {
#ifdef ET_SHADOW_MASK
  beginShadowsFromMask(distance(u_cameraPos, vWorldPos), vNormal);  // shadow.skin_resolution = half
#else
  beginShadows(vWorldPos, vNormal);
#endif
  vec3 ng = normalize(vNormal);
  vec3 v = normalize(u_cameraPos - vWorldPos);
  mat3 nd;
  vec3 ns;
  hybridNormals(ng, vTangent, vUv, u_normalSpace, nd, ns);
  vec3 albedo = u_albedo;
  if ((u_colorMapMask & 1) != 0)
    albedo = (u_albedoFromModel != 0 ? vec3(1.0) : u_albedo) * srgbToLinear(texture(u_albedoMap, vUv).rgb);
  else
    albedo *= regionTint(vUv);
  float specAlbedo = u_specularAlbedo;
  if ((u_colorMapMask & 2) != 0) specAlbedo *= texture(u_specularMap, vUv).r;

  vec3 d = vec3(0.0), s = vec3(0.0);
  if (light0.enabled) shadeLight(lightSample(0, vWorldPos), nd, ns, ng, v, albedo, specAlbedo, d, s);
  if (light1.enabled) shadeLight(lightSample(1, vWorldPos), nd, ns, ng, v, albedo, specAlbedo, d, s);
  if (light2.enabled) shadeLight(lightSample(2, vWorldPos), nd, ns, ng, v, albedo, specAlbedo, d, s);
  if (light3.enabled) shadeLight(lightSample(3, vWorldPos), nd, ns, ng, v, albedo, specAlbedo, d, s);
  if (env.enabled) shadeEnvironment(nd, ns, v, albedo, specAlbedo, d, s);
  writeSurface(d, s, ns, u_material);
}
