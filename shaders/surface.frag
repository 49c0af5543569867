// Surface fragment shader: the spec's point-light and environment shading (1.1-1.3.1)
// with hybrid normals (1.2.2).
#include "common_lights.glsl"
#include "common_env.glsl"
#include "common_hybrid_normals.glsl"

in vec3 vWorldPos;
in vec3 vNormal;
in vec2 vUv;
in vec4 vTangent;

uniform vec3 u_cameraPos;
uniform int u_material;
// The part's material constants, from its shading model's look group (render/gl/pass_surface.cpp):
// group.diffuse_albedo, .specular_albedo, .specular_exponent, .ior, .normal_space.
uniform vec3 u_albedo;
uniform float u_specularAlbedo;
uniform float u_specularExponent;
uniform float u_ior;
uniform int u_normalSpace;
// Colour maps: bit 0 albedo (sRGB-encoded texels), bit 1 specular albedo (red channel).
uniform int u_colorMapMask;
layout(binding = ET_TEX_ALBEDO) uniform sampler2D u_albedoMap;
layout(binding = ET_TEX_SPECULAR_ALBEDO) uniform sampler2D u_specularMap;

vec3 srgbToLinear(vec3 c) {
  return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(vec3(0.04045), c));
}

#include "common_surface_out.glsl"

float diffuseTerm(float nDotL) {
  return shading.diffuse_model == SHADING_DIFFUSE_MODEL_LAMBERT ? lambert(nDotL) : softTerminator(nDotL);
}

// Adds one light's D and S; nd: per-channel diffuse normals (hybrid normals, spec 1.2.2).
void shadeLight(LightSample ls, mat3 nd, vec3 ns, vec3 ng, vec3 v, vec3 albedo, float specAlbedo, float k,
                float ior, inout vec3 diffuse, inout vec3 specular) {
  diffuse += ls.irradiance * albedo *
             vec3(diffuseTerm(dot(nd[0], ls.l)), diffuseTerm(dot(nd[1], ls.l)), diffuseTerm(dot(nd[2], ls.l)));
  specular += ls.irradiance * specAlbedo * specularLobe(ns, ng, ls.l, v, k, ior);
}

// Environment light: D = alpha_d E_d(n_d) per channel (1.2.1), S = alpha_s E_k(r) F with
// r = 2(n_s.v)n_s - v (1.3.1).
void shadeEnvironment(mat3 nd, vec3 ns, vec3 v, vec3 albedo, float specAlbedo, float k, float ior,
                      inout vec3 diffuse, inout vec3 specular) {
  diffuse += albedo * vec3(envDiffuse(nd[0]).r, envDiffuse(nd[1]).g, envDiffuse(nd[2]).b);
  specular += specAlbedo * envSpecular(reflect(-v, ns), k) * fresnelSpec(ior, dot(ns, v));
}

void main() {
  beginShadows(vWorldPos, vNormal);
  vec3 ng = normalize(vNormal);
  vec3 v = normalize(u_cameraPos - vWorldPos);
  mat3 nd;
  vec3 ns;
  hybridNormals(ng, vTangent, vUv, u_normalSpace, nd, ns);
  vec3 albedo = u_albedo;
  float specAlbedo = u_specularAlbedo;
  if ((u_colorMapMask & 1) != 0) albedo *= srgbToLinear(texture(u_albedoMap, vUv).rgb);
  if ((u_colorMapMask & 2) != 0) specAlbedo *= texture(u_specularMap, vUv).r;
  float k = u_specularExponent;
  float ior = u_ior;

  vec3 d = vec3(0.0), s = vec3(0.0);
  if (light0.enabled) shadeLight(lightSample(0, vWorldPos), nd, ns, ng, v, albedo, specAlbedo, k, ior, d, s);
  if (light1.enabled) shadeLight(lightSample(1, vWorldPos), nd, ns, ng, v, albedo, specAlbedo, k, ior, d, s);
  if (light2.enabled) shadeLight(lightSample(2, vWorldPos), nd, ns, ng, v, albedo, specAlbedo, k, ior, d, s);
  if (light3.enabled) shadeLight(lightSample(3, vWorldPos), nd, ns, ng, v, albedo, specAlbedo, k, ior, d, s);
  if (env.enabled) shadeEnvironment(nd, ns, v, albedo, specAlbedo, k, ior, d, s);
  writeSurface(d, s, ns, u_material);
}
