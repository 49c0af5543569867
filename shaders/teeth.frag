// Teeth and gums (spec 1.2.4, 1.6): diffuse normals from the fitted cylinder
// blended with the geometry normal, specular from the dental geometry normals,
// under point lights and the environment.
#include "common_lights.glsl"
#include "common_env.glsl"
#include "common_hybrid_normals.glsl"

in vec3 vWorldPos;
in vec3 vNormal;
in vec2 vUv;  // generated dentition: x < 0.5 upper arch, x = tooth index / 28, y = height along the crown (0 gum line, 1 edge); loaded parts: the file's UVs
in vec4 vTangent;
in vec4 vPartData;  // gums parts: x = 1 on the tongue's island (render/core/part_geometry.h tongueMask);
                    // loaded teeth: xy = the crown layout of the generated dentition (MeshData::layoutUvs)

uniform vec3 u_cameraPos;
uniform int u_material;
uniform mat4 u_model;
uniform mat4 u_modelInverse;
uniform vec3 u_cylinderPoint[2];  // object space; [0] upper arch, [1] lower
uniform vec3 u_cylinderAxis[2];
// (lower gum line y, occlusal plane y, upper gum line y, procedural uv): w = 1 for the generated
// dentition (uv.x < 0.5 upper arch, uv.y crown height); 0 for loaded teeth, whose arch and crown
// height come from object-space y; -1 without a dentition (a tongue alone: n_c = n_g).
uniform vec4 u_teethLayout;
// Colour map of gums and tongue (slot "albedo", sRGB texels).
uniform int u_colorMapMask;
layout(binding = ET_TEX_ALBEDO) uniform sampler2D u_albedoMap;

vec3 srgbToLinear(vec3 c) {
  return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(vec3(0.04045), c));
}

#include "common_surface_out.glsl"

float diffuseTerm(float nDotL) {
  return shading.diffuse_model == SHADING_DIFFUSE_MODEL_LAMBERT ? lambert(nDotL) : softTerminator(nDotL);
}

float hash12(vec2 p) {
  vec3 p3 = fract(vec3(p.xyx) * 0.1031);
  p3 += dot(p3, p3.yzx + 33.33);
  return fract((p3.x + p3.y) * p3.z);
}

float valueNoise(vec3 p) {
  vec3 i = floor(p), f = fract(p);
  f = f * f * (3.0 - 2.0 * f);
  float n000 = hash12(i.xy + i.z * 17.0), n100 = hash12(i.xy + vec2(1, 0) + i.z * 17.0);
  float n010 = hash12(i.xy + vec2(0, 1) + i.z * 17.0), n110 = hash12(i.xy + vec2(1, 1) + i.z * 17.0);
  float n001 = hash12(i.xy + (i.z + 1.0) * 17.0), n101 = hash12(i.xy + vec2(1, 0) + (i.z + 1.0) * 17.0);
  float n011 = hash12(i.xy + vec2(0, 1) + (i.z + 1.0) * 17.0), n111 = hash12(i.xy + vec2(1, 1) + (i.z + 1.0) * 17.0);
  return mix(mix(mix(n000, n100, f.x), mix(n010, n110, f.x), f.y), mix(mix(n001, n101, f.x), mix(n011, n111, f.x), f.y), f.z);
}

// The teeth's procedural colour: dentin showing near the gum line, enamel above,
// translucent bluish-grey incisal edges, per-tooth shade, fine perikymata, optional stain.
vec3 toothAlbedo(vec3 pObj, float h, float toothId) {
  float toothShade = 0.94 + 0.12 * hash12(vec2(toothId * 97.0, 3.1));
  vec3 c = mix(teeth.dentin_color, teeth.enamel_color, smoothstep(0.1, 0.55, h)) * toothShade;
  float edge = smoothstep(0.82, 0.98, h) * teeth.edge_translucency;
  c = mix(c, vec3(0.34, 0.37, 0.42) * dot(c, vec3(0.33)) * 2.2, edge * 0.7);
  float perikymata = 0.5 + 0.5 * sin(pObj.y * 9.0 + valueNoise(pObj * 2.0) * 3.0);
  c *= 0.985 + 0.015 * perikymata;
  c *= 0.92 + 0.08 * valueNoise(pObj * 1.5);
  c = mix(c, vec3(0.45, 0.32, 0.15), teeth.stain * (1.0 - smoothstep(0.0, 0.35, h)) * 0.8);
  return c;
}

void main() {
  beginShadows(vWorldPos, vNormal);
  vec3 v = normalize(u_cameraPos - vWorldPos);
  vec3 ng = normalize(vNormal);
  vec3 pObj = (u_modelInverse * vec4(vWorldPos, 1.0)).xyz;
  // w = 2: loaded teeth carry the generated layout in their UVs (render/core/teeth_fit.h), their gums do not.
  bool procedural = u_teethLayout.w > 1.5 ? u_material == ET_MATERIAL_TEETH : u_teethLayout.w > 0.5;
  vec2 crownUv = u_teethLayout.w > 1.5 ? vPartData.xy : vUv;
  int arch = procedural ? (crownUv.x < 0.5 ? 0 : 1) : (pObj.y >= u_teethLayout.y ? 0 : 1);
  // Crown height: 0 at the gum line, 1 at the incisal edge.
  float h = procedural ? crownUv.y
                       : (arch == 0 ? (u_teethLayout.z - pObj.y) / max(u_teethLayout.z - u_teethLayout.y, 1e-3)
                                    : (pObj.y - u_teethLayout.x) / max(u_teethLayout.y - u_teethLayout.x, 1e-3));
  h = clamp(h, 0.0, 1.0);
  float toothId = procedural ? crownUv.x : floor(atan(pObj.x, pObj.z) * 4.5) / 28.0;
  vec3 d = pObj - u_cylinderPoint[arch];
  vec3 radial = d - dot(d, u_cylinderAxis[arch]) * u_cylinderAxis[arch];
  vec3 nc = normalize(mat3(u_model) * (length(radial) > 1e-6 ? radial : vec3(0, 0, 1)));
  if (u_teethLayout.w < -0.5) nc = ng;

  // Soft tissue: gums, and the tongue (its own part, or the tongue island of a gums part), wet
  // with the teeth's scattering blend towards the arch cylinder (spec 1.2.4) and its own colour.
  bool isTooth = u_material == ET_MATERIAL_TEETH;
  bool isTongue = u_material == ET_MATERIAL_TONGUE || (u_material == ET_MATERIAL_GUMS && vPartData.x > 0.5);
  int material = isTongue ? ET_MATERIAL_TONGUE : u_material;
  float w = isTooth ? teeth.scatter_blend : isTongue ? tongue.scatter_blend : gums.scatter_blend;
  vec3 nd = normalize(w * nc + (1.0 - w) * ng);  // spec 1.2.4: 90% by the cylinder's normals
  vec3 ns = ng;
  // Virtual Light Stage maps (spec 2: hybrid normals of the teeth with the mouth around them,
  // baked in the part's UVs, tangent space) replace the cylinder blend, per colour channel.
  mat3 ndc = mat3(nd, nd, nd);
  if (u_normalMapMask != 0) {
    mat3 ndMap;
    vec3 nsMap;
    hybridNormals(ng, vTangent, vUv, ET_NORMAL_SPACE_TANGENT, ndMap, nsMap);
    if ((u_normalMapMask & 7) != 0) ndc = ndMap;
    if ((u_normalMapMask & 8) != 0) ns = nsMap;
    nd = normalize(ndc[0] + ndc[1] + ndc[2]);  // the normal AOV
  }
  vec3 tissue = isTongue ? tongue.diffuse_albedo : gums.color;
  if (!isTooth && (u_colorMapMask & 1) != 0) tissue *= srgbToLinear(texture(u_albedoMap, vUv).rgb);
  vec3 albedo = isTooth ? toothAlbedo(pObj, h, toothId) : tissue * (0.9 + 0.2 * valueNoise(pObj * 0.8));
  float k = isTooth ? teeth.specular_exponent : isTongue ? tongue.specular_exponent : gums.specular_exponent;
  float ior = isTooth ? teeth.ior : isTongue ? tongue.ior : gums.ior;
  float specAlbedo = isTooth ? teeth.specular_albedo : isTongue ? tongue.specular_albedo : gums.specular_albedo;

  vec3 diffuse = albedo * vec3(envDiffuse(ndc[0]).r, envDiffuse(ndc[1]).g, envDiffuse(ndc[2]).b);
  vec3 specular = specAlbedo * envSpecular(reflect(-v, ns), k) * fresnelSpec(ior, dot(ns, v));
  LightSample ls[ET_MAX_LIGHTS];
  bool on[ET_MAX_LIGHTS];
  ls[0] = lightSample(0, vWorldPos); on[0] = light0.enabled;
  ls[1] = lightSample(1, vWorldPos); on[1] = light1.enabled;
  ls[2] = lightSample(2, vWorldPos); on[2] = light2.enabled;
  ls[3] = lightSample(3, vWorldPos); on[3] = light3.enabled;
  for (int i = 0; i < ET_MAX_LIGHTS; ++i) {
    if (!on[i]) continue;
    diffuse += ls[i].irradiance * albedo *
               vec3(diffuseTerm(dot(ndc[0], ls[i].l)), diffuseTerm(dot(ndc[1], ls[i].l)), diffuseTerm(dot(ndc[2], ls[i].l)));
    specular += ls[i].irradiance * specAlbedo * specularLobe(ns, ng, ls[i].l, v, k, ior);
  }
  writeSurface(diffuse, specular, nd, material);
}
