#include "render/offline/path_tracer.h"
#include "render/offline/path_tracer_impl.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

#include "render/core/camera.h"
#include "render/core/cpu_reference.h"
#include "render/core/lash_strands.h"
#include "render/core/part_geometry.h"
#include "render/core/eye_textures.h"
#include "render/core/material_constants.h"
#include "render/core/mesh_import.h"
#include "render/core/mouth_albedo.h"
#include "render/core/params.h"
#include "render/core/pupil.h"
#include "render/core/shading.h"
#include "render/offline/environment_light.h"
#include "render/offline/path_bsdf.h"
#include "render/offline/path_lights.h"
#include "render/offline/media.h"
#include "render/offline/path_optics.h"
#include "render/offline/ray_scene.h"
#include "render/offline/sampling.h"

namespace eyetooth {

namespace {

// ---- textures ----------------------------------------------------------------------------------

// Bilinear lookup at GL texture coordinates (t = 0 the image's bottom row, as uploadTexture flips
// it); wraps in u when `wrapU`, else clamps.
dvec3 sampleImage(const Image& img, double u, double v, bool wrapU) {
  if (img.width <= 0 || img.height <= 0) return dvec3(1.0);
  const double x = u * img.width - 0.5, y = (1.0 - v) * img.height - 0.5;
  const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
  const double fx = x - x0, fy = y - y0;
  auto at = [&](int xi, int yi) {
    xi = wrapU ? ((xi % img.width) + img.width) % img.width : std::clamp(xi, 0, img.width - 1);
    yi = std::clamp(yi, 0, img.height - 1);
    const float* p = img.at(xi, yi);
    return dvec3(p[0], p[1], p[2]);
  };
  return glm::mix(glm::mix(at(x0, y0), at(x0 + 1, y0), fx), glm::mix(at(x0, y0 + 1), at(x0 + 1, y0 + 1), fx), fy);
}

dvec2 scleraUv(const dvec3& dir) {
  const double theta = std::acos(std::clamp(dir.z, -1.0, 1.0)), r = theta / kPi;
  const double l = std::sqrt(dir.x * dir.x + dir.y * dir.y);
  const dvec2 a = l > 1e-9 ? dvec2(dir.x, dir.y) / l : dvec2(1.0, 0.0);
  return dvec2(0.5) + 0.5 * r * a;
}

double smoothstep(double a, double b, double x) {
  const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

}  // namespace

namespace {

// Rays traced by this thread since its last flush into Impl::rayCount (a shared atomic per ray
// would bounce its cache line between the cores).
thread_local uint64_t t_rays = 0;

dvec3 eyeLocalPoint(const SceneEye& e, const dvec3& p) { return dvec3(e.worldToEye * glm::vec4(glm::vec3(p), 1.0f)); }
dvec3 eyeToWorldPoint(const SceneEye& e, const dvec3& q) { return dvec3(e.eyeToWorld * glm::vec4(glm::vec3(q), 1.0f)); }
dvec3 eyeToWorldDir(const SceneEye& e, const dvec3& d) { return glm::normalize(dvec3(glm::mat3(e.eyeToWorld) * glm::vec3(d))); }
dvec3 worldToEyeDir(const SceneEye& e, const dvec3& d) { return glm::normalize(dvec3(glm::mat3(e.worldToEye) * glm::vec3(d))); }

}  // namespace

PathTracer::Impl::Hit PathTracer::Impl::intersect(const dvec3& o, const dvec3& d, double tMax, bool inside,
                                                   int eyeIndex) const {
  Hit best;
  best.t = tMax;
  if (inside) {
    // In the anterior chamber of eye `eyeIndex`: the cornea from inside, or the iris plane.
    const SceneEye& e = eyes[size_t(eyeIndex)];
    const dvec3 oL = eyeLocalPoint(e, o), dL = worldToEyeDir(e, d);
    const double scale = glm::length(dvec3(glm::mat3(e.worldToEye) * glm::vec3(d)));
    double tc = kInf, ti = kInf;
    if (auto c = corneaRayT(e.model, oL, dL, 1e-6)) tc = *c;
    if (dL.z < 0.0) ti = (e.model.irisZ() - oL.z) / dL.z;
    const double tl = std::min(tc, ti);
    if (!std::isfinite(tl) || tl <= 0.0) return Hit{};
    Hit h;
    h.eye = eyeIndex;
    h.local = oL + dL * tl;
    h.p = eyeToWorldPoint(e, h.local);
    h.t = tl / scale;
    if (tc < ti) {
      h.kind = Hit::Kind::Cornea;
      h.n = h.ng = eyeToWorldDir(e, e.model.corneaNormal(h.local));
    } else {
      h.kind = Hit::Kind::IrisPlane;
      h.n = h.ng = eyeToWorldDir(e, dvec3(0, 0, 1));
    }
    return h;
  }
  if (rays) {
    const RayHit rh = rays->intersect(glm::vec3(o), glm::vec3(d), float(eps), float(std::min(tMax, 1e30)));
    ++t_rays;
    if (rh.hit() && rh.t < best.t) {
      const RayScene::Surface sf = rays->surface(rh, glm::vec3(o), glm::vec3(d));
      best.kind = Hit::Kind::Mesh;
      best.t = rh.t;
      best.part = rh.part;
      best.p = o + d * double(rh.t);
      best.ng = dvec3(sf.geometricNormal);
      best.n = dvec3(sf.normal);
      best.uv = dvec2(sf.uv);
      best.prim = rh.prim;
      best.bary = rh.bary;
    }
  }
  for (size_t i = 0; i < eyes.size(); ++i) {
    const SceneEye& e = eyes[i];
    const dvec3 oL = eyeLocalPoint(e, o);
    const dvec3 dRaw = dvec3(glm::mat3(e.worldToEye) * glm::vec3(d));
    const double scale = glm::length(dRaw);
    const dvec3 dL = dRaw / scale;
    const EyeHit eh = eyeballIntersect(e.model, oL, dL, eps * scale);
    if (!eh.hit) continue;
    const double t = eh.t / scale;
    if (t >= best.t) continue;
    best.kind = eh.cornea ? Hit::Kind::Cornea : Hit::Kind::Sclera;
    best.t = t;
    best.eye = int(i);
    best.part = -1;
    best.local = oL + dL * eh.t;
    best.p = eyeToWorldPoint(e, best.local);
    best.n = best.ng = eyeToWorldDir(e, eh.normal);
  }
  return best.kind == Hit::Kind::None ? Hit{} : best;
}

bool PathTracer::Impl::occluded(const dvec3& o, const dvec3& d, double dist) const {
  const double tMax = std::isinf(dist) ? 1e30 : dist * (1.0 - 1e-4);
  if (rays) {
    ++t_rays;
    if (rays->occluded(glm::vec3(o), glm::vec3(d), float(eps), float(tMax))) return true;
  }
  for (const SceneEye& e : eyes) {
    const dvec3 oL = eyeLocalPoint(e, o);
    const dvec3 dRaw = dvec3(glm::mat3(e.worldToEye) * glm::vec3(d));
    const double scale = glm::length(dRaw);
    const EyeHit eh = eyeballIntersect(e.model, oL, dRaw / scale, eps * scale);
    // The eyeball (cornea included: light reaches inside only through PathTracer's iris term).
    if (eh.hit && eh.t / scale < tMax) return true;
  }
  return false;
}

dvec3 PathTracer::Impl::background(const dvec3& d) const {
  if (envOn && backgroundEnv) return env->radiance(d);
  return backgroundColor;
}

Material PathTracer::Impl::materialAt(const Hit& hit) const {
  Material m;
  if (hit.kind == Hit::Kind::Mesh) {
    const PartMaterial& pm = parts[size_t(hit.part)];
    m = pm.base;
    if (pm.skinRegions) m.albedo *= skinRegionTint(skinConstants, hit.uv);
    if (pm.albedoMap) m.albedo *= sampleImage(*pm.albedoMap, hit.uv.x, hit.uv.y, true);
    if (pm.mouth) {
      const glm::vec3 pObj(pm.worldToObject * glm::vec4(glm::vec3(hit.p), 1.0f));
      if (pm.mouth == 1) {
        glm::vec2 crown(hit.uv);
        const MeshData& mesh = *pm.mesh;
        if (pm.dentition.teethUv && !mesh.layoutUvs.empty() && hit.prim >= 0) {
          const uint32_t* tri = &mesh.indices[3 * size_t(hit.prim)];
          crown = (1.0f - hit.bary.x - hit.bary.y) * mesh.layoutUvs[tri[0]] + hit.bary.x * mesh.layoutUvs[tri[1]] +
                  hit.bary.y * mesh.layoutUvs[tri[2]];
        }
        float h, id;
        toothCrownAt(pm.dentition, crown, pObj, true, h, id);
        m.albedo = dvec3(toothAlbedoAt(look, pObj, h, id));
      } else {
        m.albedo = dvec3(mouthTissueAlbedoAt(glm::vec3(m.albedo), pObj));
      }
    }
    return m;
  }
  const SceneEye& e = eyes[size_t(hit.eye)];
  m.eye = hit.eye;
  if (hit.kind == Hit::Kind::Cornea) {
    m.kind = Material::Kind::Dielectric;
    m.materialId = ET_MATERIAL_CORNEA;
    m.ior = look.f(P::cornea_ior);
    return m;
  }
  if (hit.kind == Hit::Kind::Sclera) {
    m.materialId = ET_MATERIAL_SCLERA;
    m.albedo = (scleraTex.width ? sampleImage(scleraTex, scleraUv(glm::normalize(hit.local)).x,
                                              scleraUv(glm::normalize(hit.local)).y, false)
                                : scleraAlbedoConst) *
               scleraTint;
    m.specAlbedo = look.f(P::sclera_specular_albedo);
    m.k1 = m.k2 = look.f(P::sclera_specular_exponent);
    m.ior = look.f(P::sclera_ior);
    m.scatters = settings.brdf == PathSettings::Brdf::Physical && scleraProfile >= 0;
    m.profile = scleraProfile;
    return m;
  }
  // The iris plane seen from the anterior chamber: iris, pupil, or the chamber's wall beyond.
  m.insideEye = true;
  m.materialId = ET_MATERIAL_IRIS;
  const double irisR = e.model.limbusRadius, pupilR = std::min(0.5 * pupilMm, irisR * 0.95);
  const double rho = std::sqrt(hit.local.x * hit.local.x + hit.local.y * hit.local.y);
  if (rho <= pupilR) {
    m.albedo = dvec3(0.004);  // the pupil: as eye.frag, light that enters rarely returns
  } else if (rho <= irisR) {
    const double t = std::clamp((rho - pupilR) / (irisR - pupilR), 0.0, 1.0);
    const double u = std::atan2(hit.local.y, hit.local.x) / (2.0 * kPi) + 0.5;
    dvec3 a = irisTex.width ? sampleImage(irisTex, u, t, true) : dvec3(0.25, 0.15, 0.08);
    a *= irisTint * (1.0 - limbalRing * smoothstep(0.82, 1.0, t));  // pigment, not the darkening curve
    m.albedo = a;
  } else {
    const dvec3 dir = glm::normalize(hit.local);
    m.albedo = (scleraTex.width ? sampleImage(scleraTex, scleraUv(dir).x, scleraUv(dir).y, false) : scleraAlbedoConst) *
               scleraTint * 0.35;
    m.materialId = ET_MATERIAL_CORNEA;
  }
  return m;
}

// Direct light at a surface point, for the physical BRDF (MIS with the BSDF's sampling).
// `diffuseOnly`: a subsurface exit (f = 1/pi); `specOnly` via m.albedo == 0 (a subsurface entry).
dvec3 PathTracer::Impl::directLight(const Material& m, const dvec3& p, const dvec3& n, const dvec3& ng, const dvec3& wo,
                                    bool diffuseOnly, Rng& rng) const {
  dvec3 out(0.0);
  const bool diffuseLobe = diffuseOnly || maxOf(m.albedo) > 0.0;
  const double pSpec = diffuseOnly ? 0.0 : chooseSpecular(m, n, wo, diffuseLobe);
  const dvec3 origin = p + ng * eps;
  auto bsdf = [&](const dvec3& wi, double& pdf) {
    const double cosI = glm::dot(n, wi);
    pdf = 0.0;
    if (cosI <= 0.0 || glm::dot(ng, wi) <= 0.0) return dvec3(0.0);
    dvec3 f(0.0);
    if (diffuseOnly) f = dvec3(1.0 / kPi);
    else if (diffuseLobe) f = m.albedo / kPi;
    if (pSpec > 0.0) f += dvec3(specularF(m, n, wo, wi));
    pdf = (1.0 - pSpec) * cosI / kPi + (pSpec > 0.0 ? pSpec * specularPdf(m, n, wo, wi) : 0.0);
    return f * cosI;
  };
  for (const TracerLight& L : lights) {
    const Rng::Pair u = rng.uniform2();
    const LightSample s = sampleLight(L, p, u.a, u.b);
    if (!s.valid) continue;
    double pdfB;
    const dvec3 fc = bsdf(s.l, pdfB);
    if (maxOf(fc) <= 0.0 || occluded(origin, s.l, s.dist)) continue;
    if (s.pdf <= 0.0) out += fc * s.value;
    else out += fc * s.value / s.pdf * powerHeuristic(s.pdf, pdfB);
  }
  if (envOn) {
    dvec3 l;
    double pdfL;
    const Rng::Pair u = rng.uniform2();
    const dvec3 Le = env->sample(u.a, u.b, l, pdfL);
    double pdfB;
    const dvec3 fc = bsdf(l, pdfB);
    if (pdfL > 0.0 && maxOf(fc) > 0.0 && maxOf(Le) > 0.0 && !occluded(origin, l, kInf))
      out += fc * Le / pdfL * powerHeuristic(pdfL, pdfB);
  }
  return out;
}

// The spec BRDF mode's direct light: the raster's formulas, delta lights, shadow rays.
dvec3 PathTracer::Impl::specDirect(const Material& m, const dvec3& p, const dvec3& n, const dvec3& ng,
                                   const dvec3& wo) const {
  const bool lambertModel = look.i(P::shading_diffuse_model) == 1;
  dvec3 out(0.0);
  for (const TracerLight& L : lights) {
    dvec3 l, e = L.E;
    double dist = kInf;
    if (L.directional) {
      l = L.dir;
    } else {
      const dvec3 d = L.pos - p;
      const double d2 = std::max(glm::dot(d, d), 1e-12);
      dist = std::sqrt(d2);
      l = d / dist;
      e /= d2;
    }
    const double nl = glm::dot(n, l);
    dvec3 c = m.albedo * (lambertModel ? shading::lambert(nl) : shading::softTerminator(nl));
    const bool physicalSpec = look.i(P::shading_light_specular) == 1;
    c += dvec3(m.specAlbedo * ((1.0 - m.mix) * shading::specular(n, ng, l, wo, m.k1, m.ior, physicalSpec) +
                               m.mix * shading::specular(n, ng, l, wo, m.k2, m.ior, physicalSpec)));
    if (maxOf(c) <= 0.0) continue;
    // Light at grazing angles still reaches the soft terminator: shadow rays from just off the surface.
    if (occluded(p + ng * eps, l, dist)) continue;
    out += e * c;
  }
  return out;
}

// Light reaching a point of the iris plane through the cornea from each light (a caustic: the
// one refracted path is found by Newton's method, render/offline/path_optics.h), as the
// Lambertian radiance albedo / pi x E_iris.
dvec3 PathTracer::Impl::irisDirect(const Hit& hit, const Material& m, Rng& rng) const {
  const SceneEye& e = eyes[size_t(hit.eye)];
  dvec3 out(0.0);
  for (const TracerLight& L : lights) {
    // The light's direction from the eye (a point light is far compared with the eye), sampled
    // over its cone or sphere.
    dvec3 axis = L.dir, value = kPi * L.E;
    double cosMax = L.cosHalf, dist = kInf;
    if (!L.directional) {
      const dvec3 d = L.pos - dvec3(e.centre);
      const double d2 = std::max(glm::dot(d, d), 1e-12);
      dist = std::sqrt(d2);
      axis = d / dist;
      value = kPi * L.E / d2;
      if (!L.delta()) {
        const double sinMax = std::min(L.radius / dist, 0.999);
        cosMax = std::sqrt(1.0 - sinMax * sinMax);
      } else {
        cosMax = 1.0;
      }
    }
    dvec3 l = axis;
    if (cosMax < 1.0 - 1e-12) {
      const Rng::Pair u = rng.uniform2();
      l = sampleCone(axis, cosMax, u.a, u.b);
      value = L.Le * (2.0 * kPi * (1.0 - cosMax));  // Le / pdf
    }
    const dvec3 lL = worldToEyeDir(e, l);
    const CausticPath cp = refractedLightPath(e.model, look.f(P::cornea_ior), hit.local, lL);
    if (!cp.found) continue;
    const dvec3 entryW = eyeToWorldPoint(e, cp.corneaPoint);
    const dvec3 nW = eyeToWorldDir(e, e.model.corneaNormal(cp.corneaPoint));
    if (occluded(entryW + nW * eps, l, dist)) continue;
    out += m.albedo / kPi * value * cp.transmission * cp.irradianceGain;
  }
  // The environment the same way: one importance-sampled direction, refracted to x. (Paths that
  // leave the eye after an iris vertex and escape add no environment light: it is counted here.)
  // Several directions: the caustic's gain varies fast near the limbus (high variance).
  constexpr int kEnvSamples = 4;
  for (int k = 0; envOn && k < kEnvSamples; ++k) {
    dvec3 l;
    double pdf;
    const Rng::Pair u = rng.uniform2();
    const dvec3 Le = env->sample(u.a, u.b, l, pdf);
    if (pdf <= 0.0 || maxOf(Le) <= 0.0) continue;
    const CausticPath cp = refractedLightPath(e.model, look.f(P::cornea_ior), hit.local, worldToEyeDir(e, l));
    if (!cp.found) continue;
    const dvec3 entryW = eyeToWorldPoint(e, cp.corneaPoint);
    const dvec3 nW = eyeToWorldDir(e, e.model.corneaNormal(cp.corneaPoint));
    if (!occluded(entryW + nW * eps, l, kInf))
      out += m.albedo / kPi * Le / (pdf * kEnvSamples) * cp.transmission * cp.irradianceGain;
  }
  return out;
}

// A subsurface path's exit point: Christensen-Burley radius sampled for one channel (MIS over the
// three), a probe along -n through the disk's point onto the same part (or the analytic sclera).
// `weight` carries albedo x profile / pdf. False: no exit found (the entry point is used).
bool PathTracer::Impl::subsurfaceExit(const Hit& hit, const Material& m, Rng& rng, int channel, dvec3& po, dvec3& no,
                                      dvec3& ns, dvec3& weight) const {
  const DiffusionProfile3& prof = profiles[size_t(m.profile)];
  const int ch = channel >= 0 ? channel : std::min(2, int(rng.uniform() * 3.0f));
  const double r = prof.sampleRadius(ch, rng.uniform());
  const double phi = 2.0 * kPi * rng.uniform();
  dvec3 t, b;
  sampling::frame(hit.ng, t, b);
  const dvec3 offset = (t * std::cos(phi) + b * std::sin(phi)) * r;
  dvec3 q, nq, shadingN(0.0);
  if (hit.kind == Hit::Kind::Sclera) {
    const SceneEye& e = eyes[size_t(hit.eye)];
    const dvec3 qL = glm::normalize(hit.local + dvec3(glm::mat3(e.worldToEye) * glm::vec3(offset))) * e.model.scleraRadius;
    if (qL.z >= e.model.limbusZ()) return false;
    q = eyeToWorldPoint(e, qL);
    nq = eyeToWorldDir(e, glm::normalize(qL));
  } else {
    const double hgt = prof.maxRadius;
    const dvec3 start = hit.p + offset + hit.ng * hgt;
    const RayHit rh = rays->intersectPart(glm::vec3(start), glm::vec3(-hit.ng), 0.0f, float(2.0 * hgt), hit.part);
    ++t_rays;
    if (!rh.hit()) return false;
    const RayScene::Surface sf = rays->surface(rh, glm::vec3(start), glm::vec3(-hit.ng));
    q = start - hit.ng * double(rh.t);
    nq = dvec3(sf.geometricNormal);
    shadingN = dvec3(sf.normal);
    if (glm::dot(nq, hit.ng) < 0.0) nq = -nq;
    if (glm::dot(shadingN, nq) < 0.0) shadingN = -shadingN;
  }
  const double dist = glm::length(q - hit.p);
  const double cosN = std::abs(glm::dot(nq, hit.ng));
  if (cosN < 1e-3) return false;
  // pdf per unit area of the exit: the sampled channel's radial density on the disk (or the
  // three channels' mean, MIS), / |n.n_o|.
  double pdf = 0.0;
  if (channel >= 0) {
    pdf = prof.channel[channel].eval(r);
  } else {
    for (int c = 0; c < 3; ++c) pdf += prof.channel[c].eval(r) / 3.0;
  }
  pdf /= cosN;
  if (pdf <= 0.0) return false;
  for (int c = 0; c < 3; ++c)
    weight[c] = channel >= 0 && c != channel ? 0.0 : m.albedo[c] * prof.channel[c].eval(dist) / pdf;
  po = q;
  no = nq;
  ns = glm::dot(shadingN, shadingN) > 0.0 ? shadingN : nq;
  return true;
}

void PathTracer::Impl::firstHitAovs(dvec3 o, const dvec3& d, int& material, dvec3& normal, double& depth) const {
  material = 0;
  const dvec3 eye(camera.position);
  for (int k = 0; k < 8; ++k) {
    const Hit hit = intersect(o, d, kInf, false, -1);
    if (hit.kind == Hit::Kind::None) return;
    const Material m = materialAt(hit);
    if (hit.kind == Hit::Kind::Mesh && m.kind == Material::Kind::ThinCoat) {
      o = hit.p + d * eps;  // overlays keep the surface below in the AOVs, as the raster's
      continue;
    }
    material = m.materialId;
    if (hit.kind == Hit::Kind::Cornea) {
      // As eye.frag: iris where the refracted view reaches the iris disc.
      const SceneEye& e = eyes[size_t(hit.eye)];
      const dvec3 dL = worldToEyeDir(e, d);
      if (auto ih = traceToIris(e.model, look.f(P::cornea_ior), hit.local - dL * 1e-3, dL);
          ih && std::hypot(ih->irisPoint.x, ih->irisPoint.y) <= e.model.limbusRadius)
        material = ET_MATERIAL_IRIS;
    }
    normal = glm::dot(hit.n, d) > 0.0 ? -hit.n : hit.n;
    depth = glm::dot(hit.p - eye, camForward);
    return;
  }
}

dvec3 PathTracer::Impl::shadeRay(dvec3 o, dvec3 d, Rng& rng, bool camera, int* materialOut) const {
  const bool spec = settings.brdf == PathSettings::Brdf::Spec;
  dvec3 L(0.0), T(1.0);
  // MIS state of the last scattering vertex: its BSDF pdf for the direction taken, whether it
  // sampled the lights and the environment directly (then hits are weighted), whether the path
  // came out of an eye (lights were sampled there through the cornea: never count them again).
  double lastPdf = 0.0;
  bool lastNee = false, lightsDone = false;
  bool inside = false;
  int insideEye = -1;
  bool first = camera;
  for (int bounce = 0; bounce <= settings.maxBounces + 8; ++bounce) {
    const Hit hit = intersect(o, d, kInf, inside, insideEye);
    if (first && materialOut) *materialOut = hit.kind == Hit::Kind::None ? 0 : 1;  // coverage
    if (!inside && !first) {  // lights are not seen directly by the camera (as the raster's)
      double pdfLights = 0.0;
      const dvec3 Ll = lightsAlong(lights, o, d, hit.kind == Hit::Kind::None ? kInf : hit.t, pdfLights);
      if (maxOf(Ll) > 0.0 && !spec && !lightsDone)
        L += T * Ll * (lastNee ? powerHeuristic(lastPdf, pdfLights) : 1.0);
    }
    if (hit.kind == Hit::Kind::None) {
      if (first) {
        L += T * background(d);
      } else if (envOn && !(lightsDone && !spec)) {  // after an iris vertex the environment came by irisDirect
        const dvec3 Le = env->radiance(d);
        L += T * Le * (lastNee ? powerHeuristic(lastPdf, env->pdf(d)) : 1.0);
      }
      break;
    }
    first = false;
    const Material m = materialAt(hit);
    dvec3 ng = hit.ng, n = hit.n;
    const dvec3 wo = -d;
    if (m.kind == Material::Kind::Dielectric) {
      // The cornea (or a clear mesh part): Fresnel reflection or Snell refraction, chosen by F.
      // Analytic corneas know from the path whether it is inside the eye; meshes from the side
      // of their outward geometric normal.
      const bool meshDielectric = hit.kind == Hit::Kind::Mesh;
      const bool entering = meshDielectric ? glm::dot(wo, hit.ng) > 0.0 : !inside;
      const dvec3 nOut = entering ? hit.ng : -hit.ng;  // facing the incoming ray
      const double eta = entering ? 1.0 / m.ior : m.ior;
      const double cosI = std::clamp(glm::dot(wo, nOut), 0.0, 1.0);
      const double F = dielectricFresnel(cosI, eta);
      const auto refr = refractRay(d, nOut, eta);
      if (!refr || rng.uniform() < F) {
        d = glm::reflect(d, nOut);
        o = hit.p + nOut * eps;
      } else {
        d = *refr;
        o = hit.p - nOut * eps;
        if (!meshDielectric) {
          inside = entering;
          insideEye = entering ? hit.eye : -1;
        }
      }
      continue;  // a delta event keeps the MIS state of the last scattering vertex
    }
    if (hit.kind == Hit::Kind::Mesh && m.kind == Material::Kind::ThinCoat) {
      const double cosI = std::abs(glm::dot(wo, n));
      if (rng.uniform() < dielectricFresnel(cosI, 1.0 / m.ior)) {
        const dvec3 nf = glm::dot(wo, n) > 0.0 ? n : -n;
        d = glm::reflect(d, nf);
        o = hit.p + nf * eps;
      } else {
        o = hit.p + d * eps;  // thin: through, undeviated
      }
      continue;
    }
    if (glm::dot(ng, wo) < 0.0) ng = -ng;  // two-sided
    if (glm::dot(n, ng) < 0.0) n = -n;
    if (bounce > settings.maxBounces) break;

    if (spec) {
      // The real-time BRDFs; the environment through their lobes (E_d: cosine about n; E_k: the
      // normalized Phong lobe (r.w)^(k/4) about the mirror direction, over the whole sphere) with
      // full visibility, sampled by the lobes and by the environment's importance, MIS-weighted.
      L += T * specDirect(m, hit.p, n, ng, wo);
      const SpecLobes lobes = specLobes(m, n, wo);
      if (envOn) {
        dvec3 l;
        double pdfL;
        const Rng::Pair u = rng.uniform2();
        const dvec3 Le = env->sample(u.a, u.b, l, pdfL);
        double pdfB;
        const dvec3 fc = lobes.eval(l, pdfB);
        if (pdfL > 0.0 && maxOf(fc) > 0.0 && !occluded(hit.p + (glm::dot(l, ng) > 0.0 ? ng : -ng) * eps, l, kInf))
          L += T * fc * Le / pdfL * powerHeuristic(pdfL, pdfB);
      }
      dvec3 weight;
      double pdf;
      if (!lobes.sample(rng, d, weight, pdf)) break;
      T *= weight;
      o = hit.p + (glm::dot(d, ng) > 0.0 ? ng : -ng) * eps;
      lastPdf = pdf;
      lastNee = true;
    } else {
      dvec3 p = hit.p;
      const bool sss = m.scatters && m.profile >= 0;
      const double pSpec = chooseSpecular(m, n, wo, true);
      if (m.insideEye) {
        // The iris plane: lights only through the cornea's caustic; the environment by the paths.
        L += T * irisDirect(hit, m, rng);
        lightsDone = true;
        const Rng::Pair u = rng.uniform2();
        d = sampling::cosineDirection(n, double(u.a), double(u.b));
        T *= m.albedo;
        o = p + ng * eps;
        lastNee = false;
      } else if (sss) {
        // Entry: the specular lobes here; the diffuse light leaves at the subsurface exit.
        Material specOnly = m;
        specOnly.albedo = dvec3(0.0);
        if (m.specAlbedo > 0.0) L += T * directLight(specOnly, p, n, ng, wo, false, rng);
        if (rng.uniform() < pSpec) {
          const Rng::Triple u = rng.uniform3();
          const dvec3 wi = sampleSpecular(m, n, wo, u.a, u.b, u.c);
          const double cosI = glm::dot(n, wi);
          if (cosI <= 0.0 || glm::dot(ng, wi) <= 0.0) break;
          const double pdf = specularPdf(m, n, wo, wi);
          T *= specularF(m, n, wo, wi) * cosI / (pdf * pSpec);
          d = wi;
          o = p + ng * eps;
          lastPdf = pSpec * pdf;  // the entry's NEE used only the specular lobes with this pSpec
          lastNee = true;
        } else {
          // One exit per colour channel, each from its own profile, for the direct light (a
          // channel's weight is then about its albedo: no colour noise from the profiles'
          // different widths); the path goes on from one of them.
          const int cont = std::min(2, int(rng.uniform() * 3.0f));
          dvec3 poC = p, noC = ng, nsC = n, wC(0.0);
          for (int c = 0; c < 3; ++c) {
            dvec3 po = p, no = ng, ns = n, wgt(0.0);
            wgt[c] = m.albedo[c];
            subsurfaceExit(hit, m, rng, c, po, no, ns, wgt);
            const dvec3 direct = directLight(m, po, ns, no, ns, true, rng);
            L[c] += T[c] * wgt[c] / (1.0 - pSpec) * direct[c];
            if (c == cont) {
              poC = po;
              noC = no;
              nsC = ns;
              wC = wgt * 3.0;
            }
          }
          T *= wC / (1.0 - pSpec);
          const dvec3 po = poC, no = noC, ns = nsC;
          const Rng::Pair u = rng.uniform2();
          d = sampling::cosineDirection(ns, double(u.a), double(u.b));
          if (glm::dot(d, no) <= 0.0) break;
          o = po + no * eps;
          lastPdf = glm::dot(ns, d) / kPi;
          lastNee = true;
        }
      } else {
        L += T * directLight(m, p, n, ng, wo, false, rng);
        dvec3 wi;
        if (rng.uniform() < pSpec) {
          const Rng::Triple u = rng.uniform3();
          wi = sampleSpecular(m, n, wo, u.a, u.b, u.c);
        } else {
          const Rng::Pair u = rng.uniform2();
          wi = sampling::cosineDirection(n, double(u.a), double(u.b));
        }
        const double cosI = glm::dot(n, wi);
        if (cosI <= 0.0 || glm::dot(ng, wi) <= 0.0) break;
        const double pdf = (1.0 - pSpec) * cosI / kPi + (pSpec > 0.0 ? pSpec * specularPdf(m, n, wo, wi) : 0.0);
        const dvec3 f = m.albedo / kPi + dvec3(pSpec > 0.0 ? specularF(m, n, wo, wi) : 0.0);
        T *= f * cosI / pdf;
        d = wi;
        o = p + ng * eps;
        lastPdf = pdf;
        lastNee = true;
      }
      lightsDone = lightsDone && m.insideEye;
    }
    if (bounce >= 3) {  // Russian roulette
      const double q = std::min(0.95, maxOf(T));
      if (rng.uniform() >= q) break;
      T /= q;
    }
    if (maxOf(T) <= 0.0 || !std::isfinite(T.x + T.y + T.z)) break;
  }
  return L;
}

PathTracer::~PathTracer() = default;

bool PathTracer::addSamples(int count, const PathProgressFn& progress, const std::atomic<bool>* cancel) {
  Impl& I = *impl_;
  if (count <= 0) return true;
  std::vector<double> pass(I.sum.size(), 0.0);
  const bool firstPass = I.done == 0;
  const int first = I.done;
  const bool ok = sampling::parallelRows(
      I.h, I.settings.threadCount(), cancel,
      [&](int y) {
        for (int x = 0; x < I.w; ++x) {
          const size_t px = size_t(y) * I.w + x;
          if (firstPass) {  // the AOVs: the pixel centre's first hit
            glm::dvec3 o, d;
            I.camera.primaryRay(x + 0.5, y + 0.5, I.w, I.h, o, d);
            int mat = 0;
            dvec3 nrm(0.0);
            double depth = 0.0;
            I.firstHitAovs(o, d, mat, nrm, depth);
            I.material[px] = float(mat);
            I.covered[px] = mat != 0;
            I.depth[px] = mat != 0 ? float(depth) : 0.0f;
            for (int c = 0; c < 3; ++c) I.normal[px * 3 + c] = float(nrm[c]);
          }
          for (int s = first; s < first + count; ++s) {
            Rng rng(sampling::mix64(uint64_t(I.settings.seed) * 0x100000001b3ULL ^
                                    sampling::mix64((uint64_t(px) << 24) ^ uint64_t(s))));
            glm::dvec3 o, d;
            const Rng::Pair u = rng.uniform2();
            I.camera.primaryRay(x + u.a, y + u.b, I.w, I.h, o, d);
            int mat = 0;
            dvec3 L = I.shadeRay(o, d, rng, true, &mat);
            if (!std::isfinite(L.x + L.y + L.z)) L = dvec3(0.0);
            for (int c = 0; c < 3; ++c) pass[px * 4 + c] += L[c];
            pass[px * 4 + 3] += mat != 0 ? 1.0 : 0.0;
          }
        }
        I.rayCount.fetch_add(t_rays, std::memory_order_relaxed);
        t_rays = 0;
      },
      [&](int rowsDone) {
        if (progress) progress(double(rowsDone) / I.h);
      });
  if (!ok) return false;
  for (size_t i = 0; i < pass.size(); ++i) I.sum[i] += pass[i];
  I.done += count;
  return true;
}

int PathTracer::samplesDone() const { return impl_->done; }
int PathTracer::width() const { return impl_->w; }
int PathTracer::height() const { return impl_->h; }
uint64_t PathTracer::rays() const { return impl_->rayCount.load(); }
double PathTracer::pupilDiameterMm() const { return impl_->pupilMm; }

Image PathTracer::beauty() const {
  const Impl& I = *impl_;
  Image img(I.w, I.h, 4);
  if (I.done == 0) return img;
  const double inv = 1.0 / I.done;
  for (size_t i = 0; i < size_t(I.w) * I.h; ++i) {
    for (int c = 0; c < 3; ++c) img.pixels[i * 4 + c] = float(I.sum[i * 4 + c] * inv * I.exposure);
    img.pixels[i * 4 + 3] = float(I.sum[i * 4 + 3] * inv);
  }
  return img;
}

namespace {

// A 4-channel AOV image: `fill(pixel, rgb)` writes the first channels, alpha is coverage.
template <class Fill>
Image aovImage(int w, int h, const std::vector<unsigned char>& covered, const Fill& fill) {
  Image img(w, h, 4);
  for (size_t i = 0; i < size_t(w) * h; ++i) {
    fill(i, &img.pixels[i * 4]);
    img.pixels[i * 4 + 3] = covered[i] ? 1.0f : 0.0f;
  }
  return img;
}

}  // namespace

Image PathTracer::normalAov() const {
  const Impl& I = *impl_;
  return aovImage(I.w, I.h, I.covered, [&](size_t i, float* px) {
    for (int c = 0; c < 3; ++c) px[c] = I.normal[i * 3 + c];
  });
}

Image PathTracer::depthAov() const {
  const Impl& I = *impl_;
  return aovImage(I.w, I.h, I.covered, [&](size_t i, float* px) { px[0] = I.depth[i]; });
}

Image PathTracer::materialAov() const {
  const Impl& I = *impl_;
  return aovImage(I.w, I.h, I.covered, [&](size_t i, float* px) { px[0] = I.material[i]; });
}

Image displayFromLinear(const Image& src, const Look& look) {
  Image out = src;
  const bool filmic = look.i(P::post_tonemap) == 1;
  for (size_t i = 0; i < size_t(src.width) * src.height; ++i)
    for (int c = 0; c < std::min(3, src.channels); ++c) {
      double v = src.pixels[i * src.channels + c];
      if (!std::isfinite(v)) v = 0.0;
      if (filmic) v = shading::filmic(v);
      out.pixels[i * src.channels + c] = float(shading::srgbEncode(v));
    }
  if (src.channels == 4)  // opaque, as Renderer::readDisplay: the background is part of the picture
    for (size_t i = 0; i < size_t(src.width) * src.height; ++i) out.pixels[i * 4 + 3] = 1.0f;
  return out;
}

double adaptingRadianceCpu(const SceneParts& scene, const Look& look, const Image* equirect) {
  if (scene.eyes.empty()) return 0.0;
  double sum = 0.0;
  const glm::vec3 ff = scene.faceFront;
  for (const SceneEye& e : scene.eyes)
    for (const LightParams& L : kLightParams) {
      if (!look.b(L.enabled)) continue;
      const glm::vec3 rgb = look.v3(L.color) * look.f(L.intensity);
      double lum = 0.2126 * rgb.r + 0.7152 * rgb.g + 0.0722 * rgb.b;
      glm::vec3 l = look.v3(L.position);
      if (look.i(L.type) == 1) {
        const glm::vec3 d = l - e.apex;
        lum /= std::max(double(glm::dot(d, d)), 1e-12);
        l = d;
      }
      sum += lum * std::max(0.0f, glm::dot(glm::normalize(l), ff));
    }
  sum /= double(scene.eyes.size()) * kPi;
  if (look.b(P::env_enabled) && equirect && equirect->width > 0) {
    EnvironmentReference ref(*equirect);
    const double scale = std::exp2(double(look.f(P::env_intensity)));
    const dvec3 ed = ref.diffuse(worldToEnvironment(dvec3(ff), look.f(P::env_rotation))) * scale;
    sum += luminance(ed);
  }
  return sum;
}

}  // namespace eyetooth
