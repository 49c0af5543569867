// Hybrid normal maps (spec 1.2.2; Ma et al. 2007): three diffuse normal maps, one per
// colour channel, and a specular normal map. Units ET_TEX_NORMAL_*; u_normalMapMask has
// bit i set when map i (diffuse R, G, B, specular) is bound (render/gl/pass_surface.cpp sets it
// from SceneObject::textures). Texels encode n = 2c - 1 (8-bit maps; float maps the same).
// Tangent space: (tangent, bitangent = cross(n_g, t) * w, n_g); object space: the model's
// normal matrix. Missing maps: the geometry normal.

layout(binding = ET_TEX_NORMAL_DIFFUSE_R) uniform sampler2D u_normalDiffuseR;
layout(binding = ET_TEX_NORMAL_DIFFUSE_G) uniform sampler2D u_normalDiffuseG;
layout(binding = ET_TEX_NORMAL_DIFFUSE_B) uniform sampler2D u_normalDiffuseB;
layout(binding = ET_TEX_NORMAL_SPECULAR) uniform sampler2D u_normalSpecular;
uniform int u_normalMapMask;
uniform mat3 u_normalMatrix;

vec3 decodeMapNormal(vec3 texel, vec3 ng, vec4 tangent, int space) {
  vec3 m = texel * 2.0 - 1.0;
  if (space == ET_NORMAL_SPACE_OBJECT) return normalize(u_normalMatrix * m);
  vec3 t = tangent.xyz - ng * dot(ng, tangent.xyz);
  if (dot(t, t) < 1e-12) t = abs(ng.x) < 0.9 ? cross(ng, vec3(1.0, 0.0, 0.0)) : cross(ng, vec3(0.0, 1.0, 0.0));
  t = normalize(t);
  vec3 b = cross(ng, t) * (tangent.w < 0.0 ? -1.0 : 1.0);
  return normalize(t * m.x + b * m.y + ng * m.z);
}

// nd[c]: diffuse normal of colour channel c; ns: specular normal (world space, unit).
void hybridNormals(vec3 ng, vec4 tangent, vec2 uv, int space, out mat3 nd, out vec3 ns) {
  nd = mat3(ng, ng, ng);
  ns = ng;
  if (u_normalMapMask == 0) return;
  if ((u_normalMapMask & 1) != 0) nd[0] = decodeMapNormal(texture(u_normalDiffuseR, uv).xyz, ng, tangent, space);
  if ((u_normalMapMask & 2) != 0) nd[1] = decodeMapNormal(texture(u_normalDiffuseG, uv).xyz, ng, tangent, space);
  if ((u_normalMapMask & 4) != 0) nd[2] = decodeMapNormal(texture(u_normalDiffuseB, uv).xyz, ng, tangent, space);
  if ((u_normalMapMask & 8) != 0) ns = decodeMapNormal(texture(u_normalSpecular, uv).xyz, ng, tangent, space);
}
