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
// The iris's baked diffuse normal (eye frame, 0.5 + 0.5 n; polar like u_iris), bound when bit 0 of
// u_normalMapMask is set (render/gl/pass_surface.cpp; the Virtual Light Stage, spec 2).
layout(binding = ET_TEX_IRIS_NORMAL) uniform sampler2D u_irisNormal;
uniform int u_normalMapMask;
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

// The polar iris maps (u_iris, u_irisNormal) are filtered anisotropically here, with
// ET_IRIS_ANISO_PROBES trilinear probes (shading.texture_anisotropy, a compile-time count set by
// render/gl/pass_surface.cpp for maps bound as TextureSlot::shaderFiltered) spread along the
// footprint's major axis, each with the footprint's minor width (or a 1/N share of the major
// one, if wider). Their samplers have hardware anisotropy off: llvmpipe's anisotropic path takes
// the footprint from the coordinate's implicit derivatives, which are garbage where u wraps and
// across the cornea's rim (the lanes of both branches run on a CPU), and cost 100 ms a frame at
// any resolution (docs/PERFORMANCE.md).
#ifndef ET_IRIS_ANISO_PROBES
#define ET_IRIS_ANISO_PROBES 1
#endif
vec4 textureAniso(sampler2D tex, vec2 uv, vec2 gx, vec2 gy) {
#if ET_IRIS_ANISO_PROBES <= 1
  return textureGrad(tex, uv, gx, gy);
#else
  vec2 texels = vec2(textureSize(tex, 0));
  bool xMajor = dot(gx * texels, gx * texels) >= dot(gy * texels, gy * texels);
  vec2 major = xMajor ? gx : gy, minor = xMajor ? gy : gx;
  const float n = float(ET_IRIS_ANISO_PROBES);
  vec4 sum = vec4(0.0);
  for (int i = 0; i < ET_IRIS_ANISO_PROBES; ++i)
    sum += textureGrad(tex, uv + major * ((float(i) + 0.5) / n - 0.5), major / n, minor);
  return sum / n;
#endif
}

// Texture gradients from the derivatives of a branch's inputs can be garbage where a 2×2 quad
// straddles the cornea's edge; a footprint beyond a twentieth of the texture is one anyway.
vec2 clampGrad(vec2 g) {
  float l = length(g);
  return l > 0.05 ? g * (0.05 / l) : g;
}

void main() {
  beginShadows(vWorldPos, vNormal);
  vec3 v = normalize(u_cameraPos - vWorldPos);
  vec3 camL = (u_worldToEye * vec4(u_cameraPos, 1.0)).xyz;
  vec3 pL = (u_worldToEye * vec4(vWorldPos, 1.0)).xyz;
  vec3 dL = normalize(pL - camL);
  float limbusZ = u_eyeGeometry.y;
  float irisR = limbusRadius(), pupilR = 0.5 * u_pupilDiameter;

  // The corneal trace runs for every fragment (uniform control flow), so that its screen-space
  // derivatives filter the limbus: the iris's edge seen through the cornea (rho = irisR on the
  // iris plane), the pupil's edge, and the cornea's rim on the eyeball (rhoS = irisR) blend over
  // the fragment's footprint (fwidth, mm per pixel) instead of switching between pixels.
  vec3 q, nC, irisP = vec3(0.0);
  bool hitCornea = pL.z > limbusZ - 0.02 && intersectCornea(camL, dL, q, nC);
  bool reaches = hitCornea && traceToIrisPlane(q, nC, dL, irisP);
  float rhoS = length(pL.xy), rho = length(irisP.xy);
  float fpS = max(fwidth(rhoS), 1e-4);
  float fpI = reaches ? clamp(fwidth(rho), 1e-4, 4.0 * fpS) : fpS;
  vec2 dIx = dFdx(irisP.xy), dIy = dFdy(irisP.xy);
  // The rim blends just inside the cap: beyond it the analytic cornea does not exist.
  float wCornea = hitCornea ? 1.0 - smoothstep(irisR - 1.5 * fpS, irisR, rhoS) : 0.0;
  float wIris = reaches ? 1.0 - smoothstep(irisR - fpI, irisR + fpI, rho) : 0.0;
  float wPupil = smoothstep(pupilR - fpI, pupilR + fpI, rho);  // 0 in the pupil, 1 on the iris

  vec3 dC = vec3(0.0), sC = vec3(0.0), nCo = vec3(0.0);  // cornea: the refracted iris under the tear film
  vec3 dS = vec3(0.0), sS = vec3(0.0), nS = vec3(0.0);   // sclera
  if (wCornea > 0.0) {
    vec3 nCw = toWorldDir(nC);
    vec3 pW = (u_eyeToWorld * vec4(q, 1.0)).xyz;
    vec3 ndL = vec3(0.0, 0.0, 1.0);
    vec3 albedo = texture(u_sclera, scleraUv(normalize(irisP))).rgb * sclera.tint * 0.35;  // limbus seen from inside
    if (wIris > 0.0) {
      float t = clamp((rho - pupilR) / (irisR - pupilR), 0.0, 1.0);
      float u = atan(irisP.y, irisP.x) / (2.0 * ET_PI) + 0.5;
      // (u, t)'s gradients from the iris point's: no seam where u wraps, none from the branch.
      vec2 gu = rho > 1e-5 ? vec2(-irisP.y, irisP.x) / (rho * rho * 2.0 * ET_PI) : vec2(0.0);
      vec2 gt = rho > 1e-5 ? irisP.xy / (rho * (irisR - pupilR)) : vec2(0.0);
      vec2 gx = clampGrad(vec2(dot(gu, dIx), dot(gt, dIx))), gy = clampGrad(vec2(dot(gu, dIy), dot(gt, dIy)));
      vec3 irisAlbedo = textureAniso(u_iris, vec2(u, t), gx, gy).rgb * iris.tint * irisDarkening(t);
      irisAlbedo *= 1.0 - iris.limbal_ring * smoothstep(0.82, 1.0, t);
      irisAlbedo = mix(vec3(0.004), irisAlbedo, wPupil);  // the pupil: light that enters the eye rarely returns
      albedo = mix(albedo, irisAlbedo, wIris);
      // Spec 1.5: the iris normal from the Virtual Light Stage (through the cornea), moved half-way
      // towards the concave normal for the caustics; without a bake the iris plane's +z.
      vec3 nIris = vec3(0.0, 0.0, 1.0);
      if ((u_normalMapMask & 1) != 0) nIris = normalize(textureAniso(u_irisNormal, vec2(u, t), gx, gy).xyz * 2.0 - 1.0);
      ndL = normalize(mix(nIris, concaveIrisNormal(irisP.xy), iris.caustic_blend * wIris * wPupil));
    }
    vec3 ndW = toWorldDir(ndL);
    vec3 irisW = (u_eyeToWorld * vec4(irisP, 1.0)).xyz;
    vec3 unusedSpec;
    // Light reaches the iris through the cornea: transmission (1 - F) in and out.
    float tOut = 1.0 - fresnelSpec(cornea.specular_ior, dot(nCw, v));
    dC = (shadeLights(irisW, ndW, ndW, nCw, v, albedo, 0.0, 1.0, 1.0, unusedSpec) + albedo * envDiffuse(ndW)) * tOut;
    vec3 corneaSpec;
    shadeLights(pW, nCw, nCw, nCw, v, vec3(0.0), 1.0, cornea.specular_exponent, cornea.specular_ior, corneaSpec);
    sC = corneaSpec + envSpecular(reflect(-v, nCw), cornea.specular_exponent) *
                          fresnelSpec(cornea.specular_ior, dot(nCw, v));
    nCo = nCw;
  }
  if (wCornea < 1.0) {
    // Sclera: diffuse normal blended towards the face front (spec 1.2.4), bumped specular normal.
    vec3 ng = normalize(vNormal);
    vec3 nd = normalize(sclera.scatter_blend * u_faceFront + (1.0 - sclera.scatter_blend) * ng);
    vec3 dir = normalize(pL);
    vec3 t1 = normalize(cross(abs(dir.y) < 0.99 ? vec3(0, 1, 0) : vec3(1, 0, 0), dir));
    vec3 t2 = cross(dir, t1);
    float delta = 1.0 / float(textureSize(u_sclera, 0).x);  // about one texel, in radians · (1/π) scale
    float stepRad = delta * ET_PI * 2.0;
    vec4 s0 = texture(u_sclera, scleraUv(dir));  // albedo and height here: one fetch
    float h0 = s0.a;
    float h1 = scleraHeight(normalize(dir + t1 * stepRad));
    float h2 = scleraHeight(normalize(dir + t2 * stepRad));
    float stepMm = stepRad * (u_eyeShape.z > 0.0 ? u_eyeShape.z : eye.sclera_radius);
    vec3 nsL = normalize(dir - sclera.bump_strength * kBumpDepthMm * ((h1 - h0) / stepMm * t1 + (h2 - h0) / stepMm * t2));
    vec3 ns = toWorldDir(nsL);
    vec3 albedo = s0.rgb * sclera.tint;
    dS = shadeLights(vWorldPos, nd, ns, ng, v, albedo, sclera.specular_albedo, sclera.specular_exponent,
                          sclera.ior, sS);
    dS += albedo * envDiffuse(nd);
    sS += sclera.specular_albedo * envSpecular(reflect(-v, ns), sclera.specular_exponent) *
                fresnelSpec(sclera.ior, dot(ns, v));
    nS = ns;
  }
  vec3 diffuse = mix(dS, dC, wCornea), specular = mix(sS, sC, wCornea);
  vec3 normalOut = normalize(mix(nS, nCo, wCornea));
  // The material AOV: iris wherever the iris (or pupil) contributes, cornea where the cornea shows
  // the limbus, else sclera.
  int material = wCornea * wIris > 0.0 ? ET_MATERIAL_IRIS : wCornea >= 0.5 ? ET_MATERIAL_CORNEA : ET_MATERIAL_SCLERA;
  writeSurface(diffuse, specular, normalOut, material);
  if (shading.debug_view == SHADING_DEBUG_VIEW_IRIS_HIT) {
    vec3 c = vec3(0.0);
    if (reaches && rhoS < irisR + 0.02) c = vec3(irisP.xy, 1.0);
    outLinear = vec4(c, 1.0);
  }
}
