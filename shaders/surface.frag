// Surface fragment shader: the spec's point-light shading (1.2.1, 1.3.1).
#include "common_lights.glsl"

in vec3 vWorldPos;
in vec3 vNormal;
in vec2 vUv;
in vec4 vTangent;

uniform vec3 u_cameraPos;
uniform int u_material;

layout(location = 0) out vec4 outLinear;

float diffuseTerm(float nDotL) {
  return shading.diffuse_model == SHADING_DIFFUSE_MODEL_LAMBERT ? lambert(nDotL) : softTerminator(nDotL);
}

// Diffuse + specular of one light; nd: per-channel diffuse normals (hybrid normals, spec 1.2.2).
vec3 shadeLight(LightSample ls, mat3 nd, vec3 ns, vec3 ng, vec3 v, vec3 albedo, float specAlbedo, float k,
                float ior) {
  vec3 d = albedo * vec3(diffuseTerm(dot(nd[0], ls.l)), diffuseTerm(dot(nd[1], ls.l)),
                         diffuseTerm(dot(nd[2], ls.l)));
  float s = specAlbedo * specularLobe(ns, ng, ls.l, v, k, ior);
  if (shading.debug_view == SHADING_DEBUG_VIEW_DIFFUSE) s = 0.0;
  if (shading.debug_view == SHADING_DEBUG_VIEW_SPECULAR) d = vec3(0.0);
  return ls.irradiance * (d + vec3(s));
}

void main() {
  vec3 ng = normalize(vNormal);
  vec3 v = normalize(u_cameraPos - vWorldPos);
  mat3 nd = mat3(ng, ng, ng);
  vec3 ns = ng;
  vec3 albedo = surface.diffuse_albedo;
  float specAlbedo = surface.specular_albedo;
  float k = surface.specular_exponent;
  float ior = surface.ior;

  vec3 c = vec3(0.0);
  if (light0.enabled) c += shadeLight(sampleLight(ET_LIGHT_ARGS(light0), vWorldPos), nd, ns, ng, v, albedo, specAlbedo, k, ior);
  if (light1.enabled) c += shadeLight(sampleLight(ET_LIGHT_ARGS(light1), vWorldPos), nd, ns, ng, v, albedo, specAlbedo, k, ior);
  if (light2.enabled) c += shadeLight(sampleLight(ET_LIGHT_ARGS(light2), vWorldPos), nd, ns, ng, v, albedo, specAlbedo, k, ior);
  if (light3.enabled) c += shadeLight(sampleLight(ET_LIGHT_ARGS(light3), vWorldPos), nd, ns, ng, v, albedo, specAlbedo, k, ior);
  if (shading.debug_view == SHADING_DEBUG_VIEW_NORMALS) c = 0.5 + 0.5 * ns;
  outLinear = vec4(c, 1.0);
}
