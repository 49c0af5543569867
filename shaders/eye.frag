// The eye (spec 1.5): sclera with the scattering approximation (1.2.4), vessel
// texture and conjunctiva bump; cornea with reflection and refraction to the iris;
// iris with the darkening curve and the caustics approximation; an adaptive pupil.
#include "common_lights.glsl"
#include "common_eye.glsl"
#include "common_env.glsl"

in vec3 vWorldPos;
in vec3 vNormal;
in vec2 vUv;
in vec4 vTangent;

uniform vec3 u_cameraPos;
uniform vec3 u_faceFront;
// The eye's frame (render/core/scene_parts.h SceneEye): eye-local mm <-> world. For the
// generated eyeball it is the part's transform; a loaded eyeball's comes from its fitted sphere.
uniform mat4 u_eyeToWorld;
uniform mat4 u_worldToEye;
uniform float u_pupilDiameter;  // mm
layout(binding = ET_TEX_IRIS) uniform sampler2D u_iris;
layout(binding = ET_TEX_SCLERA) uniform sampler2D u_sclera;

#include "common_surface_out.glsl"

// Conjunctiva relief amplitude in mm for height 0..1 at bump_strength 1.
const float kBumpDepthMm = 0.03;

float diffuseTerm(float nDotL) {
  return shading.diffuse_model == SHADING_DIFFUSE_MODEL_LAMBERT ? lambert(nDotL) : softTerminator(nDotL);
}

vec3 toWorldDir(vec3 d) { return normalize(mat3(u_eyeToWorld) * d); }

// Sclera height (texture alpha) at eye-local direction dir.
float scleraHeight(vec3 dir) { return texture(u_sclera, scleraUv(dir)).a; }

// Diffuse + specular of all lights for normals nd (diffuse, per channel equal here), ns, ng.
vec3 shadeLights(vec3 p, vec3 nd, vec3 ns, vec3 ng, vec3 v, vec3 albedo, float specAlbedo, float k, float ior,
                 out vec3 specOut) {
  vec3 d = vec3(0.0), s = vec3(0.0);
  LightSample ls[ET_MAX_LIGHTS];
  bool on[ET_MAX_LIGHTS];
  ls[0] = lightSample(0, p); on[0] = light0.enabled;
  ls[1] = lightSample(1, p); on[1] = light1.enabled;
  ls[2] = lightSample(2, p); on[2] = light2.enabled;
  ls[3] = lightSample(3, p); on[3] = light3.enabled;
  for (int i = 0; i < ET_MAX_LIGHTS; ++i) {
    if (!on[i]) continue;
    d += ls[i].irradiance * albedo * diffuseTerm(dot(nd, ls[i].l));
    s += ls[i].irradiance * specAlbedo * specularLobe(ns, ng, ls[i].l, v, k, ior);
  }
  specOut = s;
  return d;
}

void main() {
  beginShadows(vWorldPos, vNormal);
  vec3 v = normalize(u_cameraPos - vWorldPos);
  vec3 camL = (u_worldToEye * vec4(u_cameraPos, 1.0)).xyz;
  vec3 pL = (u_worldToEye * vec4(vWorldPos, 1.0)).xyz;
  vec3 dL = normalize(pL - camL);
  float limbusZ = u_eyeGeometry.y;

  vec3 diffuse = vec3(0.0), specular = vec3(0.0), normalOut;
  int material = ET_MATERIAL_SCLERA;  // the material AOV: sclera, or iris / cornea where the cornea shows them
  vec3 q, nC;
  bool onCornea = pL.z > limbusZ - 0.02 && length(pL.xy) < eye.limbus_radius + 0.02 && intersectCornea(camL, dL, q, nC);
  if (onCornea) {
    // Cornea: tear-film reflection on top of the refracted view of the iris.
    vec3 nCw = toWorldDir(nC);
    vec3 pW = (u_eyeToWorld * vec4(q, 1.0)).xyz;
    vec3 irisP;
    bool reaches = traceToIrisPlane(q, nC, dL, irisP);
    float rho = length(irisP.xy);
    float pupilR = 0.5 * u_pupilDiameter, irisR = eye.limbus_radius;
    vec3 albedo;
    vec3 ndL = vec3(0.0, 0.0, 1.0);
    material = reaches && rho < irisR ? ET_MATERIAL_IRIS : ET_MATERIAL_CORNEA;
    if (!reaches || rho >= irisR) {
      albedo = texture(u_sclera, scleraUv(normalize(irisP))).rgb * sclera.tint * 0.35;  // limbus seen from inside
    } else if (rho < pupilR) {
      albedo = vec3(0.004);  // the pupil: light that enters the eye rarely returns
    } else {
      float t = (rho - pupilR) / (irisR - pupilR);
      float u = atan(irisP.y, irisP.x) / (2.0 * ET_PI) + 0.5;
      albedo = texture(u_iris, vec2(u, t)).rgb * iris.tint * irisDarkening(t);
      albedo *= 1.0 - iris.limbal_ring * smoothstep(0.82, 1.0, t);
      ndL = normalize(mix(vec3(0.0, 0.0, 1.0), concaveIrisNormal(irisP.xy), iris.caustic_blend));
    }
    vec3 ndW = toWorldDir(ndL);
    vec3 irisW = (u_eyeToWorld * vec4(irisP, 1.0)).xyz;
    vec3 unusedSpec;
    // Light reaches the iris through the cornea: transmission (1 - F) in and out.
    float tOut = 1.0 - fresnelSpec(cornea.specular_ior, dot(nCw, v));
    diffuse = (shadeLights(irisW, ndW, ndW, nCw, v, albedo, 0.0, 1.0, 1.0, unusedSpec) + albedo * envDiffuse(ndW)) * tOut;
    vec3 corneaSpec;
    shadeLights(pW, nCw, nCw, nCw, v, vec3(0.0), 1.0, cornea.specular_exponent, cornea.specular_ior, corneaSpec);
    specular = corneaSpec + envSpecular(reflect(-v, nCw), cornea.specular_exponent) *
                                fresnelSpec(cornea.specular_ior, dot(nCw, v));
    normalOut = nCw;
  } else {
    // Sclera: diffuse normal blended towards the face front (spec 1.2.4), bumped specular normal.
    vec3 ng = normalize(vNormal);
    vec3 nd = normalize(sclera.scatter_blend * u_faceFront + (1.0 - sclera.scatter_blend) * ng);
    vec3 dir = normalize(pL);
    vec3 t1 = normalize(cross(abs(dir.y) < 0.99 ? vec3(0, 1, 0) : vec3(1, 0, 0), dir));
    vec3 t2 = cross(dir, t1);
    float delta = 1.0 / float(textureSize(u_sclera, 0).x);  // about one texel, in radians · (1/π) scale
    float stepRad = delta * ET_PI * 2.0;
    float h0 = scleraHeight(dir);
    float h1 = scleraHeight(normalize(dir + t1 * stepRad));
    float h2 = scleraHeight(normalize(dir + t2 * stepRad));
    float stepMm = stepRad * eye.sclera_radius;
    vec3 nsL = normalize(dir - sclera.bump_strength * kBumpDepthMm * ((h1 - h0) / stepMm * t1 + (h2 - h0) / stepMm * t2));
    vec3 ns = toWorldDir(nsL);
    vec3 albedo = texture(u_sclera, scleraUv(dir)).rgb * sclera.tint;
    diffuse = shadeLights(vWorldPos, nd, ns, ng, v, albedo, sclera.specular_albedo, sclera.specular_exponent,
                          sclera.ior, specular);
    diffuse += albedo * envDiffuse(nd);
    specular += sclera.specular_albedo * envSpecular(reflect(-v, ns), sclera.specular_exponent) *
                fresnelSpec(sclera.ior, dot(ns, v));
    normalOut = ns;
  }
  writeSurface(diffuse, specular, normalOut, material);
  if (shading.debug_view == SHADING_DEBUG_VIEW_IRIS_HIT) {
    vec3 irisP = vec3(0.0);
    vec3 c = vec3(0.0);
    if (onCornea && traceToIrisPlane(q, nC, dL, irisP)) c = vec3(irisP.xy, 1.0);
    outLinear = vec4(c, 1.0);
  }
}
