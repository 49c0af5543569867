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
  vec3 ng = normalize(vNormal);
  vec3 v = normalize(u_cameraPos - vWorldPos);
  mat3 nd;
  vec3 ns;
  hybridNormals(ng, vTangent, vUv, surface.normal_space, nd, ns);
  vec3 albedo = surface.diffuse_albedo;
  float specAlbedo = surface.specular_albedo;
  float k = surface.specular_exponent;
  float ior = surface.ior;

  vec3 d = vec3(0.0), s = vec3(0.0);
  if (light0.enabled) shadeLight(sampleLight(ET_LIGHT_ARGS(light0), vWorldPos), nd, ns, ng, v, albedo, specAlbedo, k, ior, d, s);
  if (light1.enabled) shadeLight(sampleLight(ET_LIGHT_ARGS(light1), vWorldPos), nd, ns, ng, v, albedo, specAlbedo, k, ior, d, s);
  if (light2.enabled) shadeLight(sampleLight(ET_LIGHT_ARGS(light2), vWorldPos), nd, ns, ng, v, albedo, specAlbedo, k, ior, d, s);
  if (light3.enabled) shadeLight(sampleLight(ET_LIGHT_ARGS(light3), vWorldPos), nd, ns, ng, v, albedo, specAlbedo, k, ior, d, s);
  if (env.enabled) shadeEnvironment(nd, ns, v, albedo, specAlbedo, k, ior, d, s);
  writeSurface(d, s, ns, u_material);
}
