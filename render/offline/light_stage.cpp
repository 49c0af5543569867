#include "render/offline/light_stage.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "render/core/material_constants.h"
#include "render/core/noise.h"
#include "render/core/params.h"
#include "render/core/shading_models.h"
#include "render/offline/sampling.h"

namespace eyetooth {

namespace {

constexpr float kPi = 3.14159265358979323846f;

using sampling::cosineDirection;
using sampling::mix64;
using sampling::Rng;

// The shared row loop; a raised cancel flag ends the bake.
template <class Fn>
void parallelRows(int rows, int threads, const std::atomic<bool>* cancel, const Fn& fn,
                  const std::function<void(int done)>& report) {
  if (!sampling::parallelRows(rows, threads, cancel, fn, report)) throw BakeCancelled{};
}

float valueNoise2(float x, float y, uint32_t seed) { return noise::value3(x, y, 0.5f, seed); }

}  // namespace

int LightStageSettings::threadCount() const {
  return threads > 0 ? threads : int(std::max(1u, std::thread::hardware_concurrency()));
}

LightStageSettings LightStageSettings::fromLook(const Look& look) {
  LightStageSettings s;
  s.size = look.i(P::bake_size);
  s.samples = look.i(P::bake_samples);
  s.seed = uint32_t(look.i(P::bake_seed));
  s.bounces = look.i(P::bake_bounces);
  s.scattering = look.f(P::bake_scattering);
  s.detailScaleMm = look.f(P::bake_detail_scale);
  s.detailStrength = look.f(P::bake_detail_strength);
  s.gutter = look.i(P::bake_gutter);
  return s;
}

glm::vec3 bakeAlbedo(ShadingModel model, const Look& look) {
  switch (model) {
    case ShadingModel::Skin: return materialConstants(look, "skin").albedo;
    case ShadingModel::Teeth: return look.v3(P::teeth_enamel_color);
    case ShadingModel::Gums: return look.v3(P::gums_color);
    case ShadingModel::Tongue: return look.v3(P::tongue_diffuse_albedo);
    case ShadingModel::Sclera: return glm::vec3(0.75f, 0.72f, 0.68f) * look.v3(P::sclera_tint);  // a white, slightly warm sclera
    case ShadingModel::Iris: return glm::vec3(0.25f, 0.15f, 0.08f);  // mid brown
    case ShadingModel::Eyelashes: return look.v3(P::eyelashes_diffuse_albedo);
    default: return look.v3(P::surface_diffuse_albedo);
  }
}

float skinDetailHeight(const glm::vec2& qMm, double scaleMm) {
  const float s = float(std::max(scaleMm, 1e-3));
  // Pores: dips at jittered points of a cell grid of spacing s (Worley F1), radius ~0.3 s.
  const glm::vec2 p = qMm / s;
  const int cx = int(std::floor(p.x)), cy = int(std::floor(p.y));
  float f1 = 9.0f;
  float depth = 1.0f;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const uint32_t h = noise::hash(cx + dx, cy + dy, 0, 0x9e3779b9u);
      const glm::vec2 c(float(cx + dx) + 0.15f + 0.7f * noise::rand01(h), float(cy + dy) + 0.15f + 0.7f * noise::rand01(noise::hash(h)));
      const float d = glm::length(p - c);
      if (d < f1) {
        f1 = d;
        depth = 0.6f + 0.8f * noise::rand01(noise::hash(h ^ 0x51ed27u));
      }
    }
  const float r = 0.3f;
  const float t = std::max(0.0f, 1.0f - f1 / r);
  const float pore = -depth * t * t * (3.0f - 2.0f * t);
  // Fine wrinkles: ridged noise stretched 1:5 along two crossing directions (skin's
  // rhomboid micro-relief), about 6 pore spacings long.
  auto ridge = [&](glm::vec2 q, float angle, uint32_t seed) {
    const float ca = std::cos(angle), sa = std::sin(angle);
    const glm::vec2 r2(ca * q.x + sa * q.y, -sa * q.x + ca * q.y);
    const float n = valueNoise2(r2.x / 6.0f, r2.y / 1.2f, seed);
    const float v = 1.0f - std::abs(n);
    return v * v * v * v;
  };
  const float wrinkle = -(ridge(p, 0.6f, 11u) + ridge(p, -0.7f, 23u));
  return s * (0.06f * pore + 0.025f * wrinkle);
}

namespace {

// One light path from org along dir (unit): bounces off the Lambertian surroundings (albedo per
// part) until it escapes to the stage's sphere. Adds throughput x escape direction to vec[c] and
// throughput to uni. Returns the rays traced.
int tracePath(const RayScene& rays, glm::vec3 org, glm::vec3 dir, float eps, int bounces,
              const std::vector<glm::vec3>& albedo, Rng& rng, int skipEye, glm::vec3 T, glm::vec3 vec[3], glm::vec3& uni) {
  int traced = 0;
  for (int b = 0;; ++b) {
    const RayHit h = rays.intersect(org, dir, eps, 1e30f, skipEye);
    ++traced;
    if (!h.hit()) {
      for (int c = 0; c < 3; ++c) vec[c] += T[c] * dir;
      uni += T;
      return traced;
    }
    if (b >= bounces) return traced;
    const RayScene::Surface sf = rays.surface(h, org, dir);
    glm::vec3 ngh = sf.geometricNormal, nh = sf.normal;
    if (glm::dot(ngh, dir) > 0.0f) ngh = -ngh;  // the side the path arrived from
    if (glm::dot(nh, ngh) < 0.0f) nh = -nh;
    T *= albedo[size_t(h.part)];
    if (std::max({T.x, T.y, T.z}) < 1e-4f) return traced;
    org = sf.position + ngh * eps;
    const Rng::Pair u = rng.uniform2();
    dir = cosineDirection(nh, u.a, u.b);
    if (glm::dot(dir, ngh) <= 0.0f) return traced;
    skipEye = -1;  // after a bounce off the lids the path may well meet its own eyeball
  }
}

std::vector<glm::vec3> partAlbedos(const SceneParts& scene, const Look& look) {
  std::vector<glm::vec3> albedo(scene.parts.size());
  for (size_t i = 0; i < scene.parts.size(); ++i) albedo[i] = bakeAlbedo(scene.parts[i].model, look);
  return albedo;
}

// The iris of eye `part.eye`, in the polar layout, lit through its cornea.
LightStageMaps bakeIris(const SceneParts& scene, const RayScene& rays, int partIndex, const Look& look,
                        const LightStageSettings& settings, const BakeProgressFn& progress,
                        const std::atomic<bool>* cancel) {
  const auto t0 = std::chrono::steady_clock::now();
  const ScenePart& part = scene.parts[size_t(partIndex)];
  const SceneEye& eye = scene.eyes[size_t(part.eye)];
  const EyeGeometry& g = eye.model;
  LightStageMaps out;
  out.part = part.name;
  out.model = part.model;
  out.irisMap = true;
  out.medium = mediumFor(ShadingModel::Iris, look);
  const int N = std::max(16, settings.size / 2);  // the iris is a small part of the face: half the size
  out.size = N;
  const double irisR = g.limbusRadius, pupilR = std::min(irisBakePupilRadius(look), 0.9 * irisR);
  const double ior = look.f(P::cornea_ior);
  const std::vector<glm::vec3> albedo = partAlbedos(scene, look);
  const glm::vec3 irisAlbedo = bakeAlbedo(ShadingModel::Iris, look);
  const glm::mat3 toWorld(eye.eyeToWorld), toEye(eye.worldToEye);
  const float eps = rays.extent() * 2e-6f + 1e-4f;
  const int samples = std::max(1, settings.samples), strata = int(std::sqrt(double(samples)));
  out.irisNormal = Image(N, N, 3);
  out.uniform = Image(N, N, 3);
  std::atomic<uint64_t> rayCount{0};
  auto last = std::chrono::steady_clock::now();
  const int threads = settings.threadCount();
  parallelRows(
      N, threads, cancel,
      [&](int y) {
        uint64_t local = 0;
        const double t = 1.0 - (y + 0.5) / N;
        const double rho = pupilR + t * (irisR - pupilR);
        for (int x = 0; x < N; ++x) {
          const double theta = 2.0 * 3.14159265358979323846 * ((x + 0.5) / N - 0.5);
          const glm::dvec3 q(rho * std::cos(theta), rho * std::sin(theta), g.irisZ());
          Rng rng(mix64(uint64_t(settings.seed) * 0x100000001b3ULL ^ mix64(uint64_t(partIndex) << 40 ^ (size_t(y) * N + x))));
          glm::vec3 vec[3] = {glm::vec3(0.0f), glm::vec3(0.0f), glm::vec3(0.0f)};
          glm::vec3 uni(0.0f);
          for (int s = 0; s < samples; ++s) {
            float u1 = rng.uniform(), u2 = rng.uniform();
            if (s < strata * strata) {
              u1 = (float(s % strata) + u1) / float(strata);
              u2 = (float(s / strata) + u2) / float(strata);
            }
            const glm::dvec3 d(cosineDirection(glm::vec3(0, 0, 1), u1, u2));
            // Up through the aqueous to the cornea; out by Snell (eta = ior / 1), weighted by the
            // transmitted share (Schlick). Rays that meet the limbus or sclera instead are lost.
            const auto hit = intersectCornea(g, q + d * 1e-6, d);
            if (!hit) continue;
            const auto outDir = refractRay(d, -hit->normal, ior);
            if (!outDir) continue;  // total internal reflection
            const double c = std::abs(glm::dot(*outDir, hit->normal));
            const double f0 = (ior - 1.0) * (ior - 1.0) / ((ior + 1.0) * (ior + 1.0));
            const float T = float(1.0 - (f0 + (1.0 - f0) * std::pow(1.0 - c, 5.0)));
            const glm::vec3 org = glm::vec3(eye.eyeToWorld * glm::vec4(glm::vec3(hit->point), 1.0f));
            const glm::vec3 dirW = glm::normalize(toWorld * glm::vec3(*outDir));
            local += uint64_t(tracePath(rays, org, dirW, eps, settings.bounces, albedo, rng, part.eye, glm::vec3(T), vec, uni));
          }
          // The centroid of the light reaching the iris point, back in the eye's frame.
          const glm::vec3 v = vec[1];
          const glm::vec3 n = glm::length(v) > 1e-8f ? glm::normalize(toEye * v) : glm::vec3(0, 0, 1);
          float* o = out.irisNormal.at(x, y);
          o[0] = 0.5f + 0.5f * n.x;
          o[1] = 0.5f + 0.5f * n.y;
          o[2] = 0.5f + 0.5f * n.z;
          float* u = out.uniform.at(x, y);
          for (int ch = 0; ch < 3; ++ch) u[ch] = irisAlbedo[ch] * uni[ch] / float(samples);
        }
        rayCount += local;
      },
      [&](int done) {
        if (progress && (done == N || std::chrono::steady_clock::now() - last > std::chrono::milliseconds(100))) {
          last = std::chrono::steady_clock::now();
          progress(double(done) / N, rayCount.load());
        }
      });
  out.texelsCovered = size_t(N) * N;
  out.rays = rayCount.load();
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (progress) progress(1.0, out.rays);
  return out;
}

}  // namespace

double irisBakePupilRadius(const Look& look) { return 0.5 * look.f(P::pupil_diameter); }

LightStageMaps bakePart(const SceneParts& scene, const RayScene& rays, int partIndex, const Look& look,
                        const LightStageSettings& settings, const BakeProgressFn& progress,
                        const std::atomic<bool>* cancel) {
  const auto t0 = std::chrono::steady_clock::now();
  if (partIndex < 0 || partIndex >= int(scene.parts.size())) throw std::runtime_error("bake: no such part");
  const ScenePart& part = scene.parts[size_t(partIndex)];
  if (part.eye >= 0 && part.eye < int(scene.eyes.size()) &&
      (part.model == ShadingModel::Sclera || part.model == ShadingModel::Iris || part.model == ShadingModel::Cornea))
    return bakeIris(scene, rays, partIndex, look, settings, progress, cancel);
  if (!part.mesh) throw std::runtime_error("part " + part.name + " has no mesh");
  LightStageMaps out;
  out.part = part.name;
  out.model = part.model;
  out.size = settings.size;

  UvLayout L;
  if (auto e = rasterizeUvLayout(*part.mesh, part.transform, settings.size, L); !e.empty())
    throw std::runtime_error("part " + part.name + " cannot be baked: " + e);
  out.texelsCovered = L.covered;
  out.texelsOverlapping = L.overlapping;
  out.texelWorldSize = L.texelWorldSize();
  const int N = settings.size;
  const size_t texels = size_t(N) * size_t(N);

  // Albedo of every part a path may bounce off.
  const std::vector<glm::vec3> albedo = partAlbedos(scene, look);
  const glm::vec3 ownAlbedo = bakeAlbedo(part.model, look);

  // The medium and its per-channel profiles (scene units are millimetres for heads).
  out.medium = mediumFor(part.model, look);
  DiffusionProfile profile[3];
  if (out.medium.scatters && settings.scattering > 0.0) {
    const glm::dvec3 ld = diffuseMeanFreePath(out.medium), A = diffusionAlbedo(out.medium);
    for (int c = 0; c < 3; ++c) {
      profile[c] = DiffusionProfile::fromMedium(ld[c], A[c], settings.scattering);
      out.profileD[c] = profile[c].d;
    }
  }

  // Detail height (skin only): UV-space millimetres, the part's mean world length per unit u, v.
  // Only where the map resolves it: pores under 3 texels apart would alias into noise (their
  // mean effect at the texel's scale is none), so they need a larger bake.
  out.detailResolved = settings.detailScaleMm >= 3.0 * out.texelWorldSize;
  const bool detail = part.model == ShadingModel::Skin && settings.detailStrength > 0.0 && out.detailResolved;
  const glm::vec2 mmPerUv = L.unitsPerUv;
  const double strength = settings.detailStrength;
  auto shadingFrame = [&](size_t k, glm::vec3& nShade) {
    nShade = L.normal[k];
    if (!detail) return glm::vec3(0, 0, 1);
    const int x = int(k % size_t(N)), y = int(k / size_t(N));
    const glm::vec2 uv((x + 0.5f) / N, 1.0f - (y + 0.5f) / N);
    const glm::vec2 q = uv * mmPerUv;
    const float h = 0.25f * std::min(mmPerUv.x, mmPerUv.y) / float(N);  // a quarter texel, mm
    const float e = std::max(h, 0.01f);
    const float hx = (skinDetailHeight(q + glm::vec2(e, 0), settings.detailScaleMm) -
                      skinDetailHeight(q - glm::vec2(e, 0), settings.detailScaleMm)) / (2 * e);
    const float hy = (skinDetailHeight(q + glm::vec2(0, e), settings.detailScaleMm) -
                      skinDetailHeight(q - glm::vec2(0, e), settings.detailScaleMm)) / (2 * e);
    const glm::vec3 m = glm::normalize(glm::vec3(-float(strength) * hx, -float(strength) * hy, 1.0f));
    const glm::vec3 t = L.tangent[k], b = glm::cross(L.normal[k], t) * L.bitangentSign[k];
    nShade = glm::normalize(t * m.x + b * m.y + L.normal[k] * m.z);
    return m;
  };

  // ---- 1. irradiance under the four conditions: per texel, per channel, the vector term
  // (2 I_i - I_c for i = x, y, z) and the uniform term, both divided by pi ----
  std::vector<float> irr(texels * 12, 0.0f);  // [vx vy vz]xRGB, then cR cG cB
  std::vector<glm::vec3> specTangent(texels, glm::vec3(0, 0, 1));
  const float eps = rays.extent() * 2e-6f + float(out.texelWorldSize) * 1e-3f;
  const int samples = std::max(1, settings.samples);
  const int strata = int(std::sqrt(double(samples)));
  const int bounces = std::max(0, settings.bounces);
  std::atomic<uint64_t> rayCount{0};
  auto lastReport = std::chrono::steady_clock::now();
  auto report1 = [&](int done) {
    const auto now = std::chrono::steady_clock::now();
    if (progress && (done == N || now - lastReport > std::chrono::milliseconds(100))) {
      lastReport = now;
      progress(0.9 * double(done) / N, rayCount.load());
    }
  };
  const int threads = settings.threadCount();
  parallelRows(
      N, threads, cancel,
      [&](int y) {
        uint64_t localRays = 0;
        for (int x = 0; x < N; ++x) {
          const size_t k = L.index(x, y);
          if (L.prim[k] < 0) continue;
          glm::vec3 nShade;
          specTangent[k] = shadingFrame(k, nShade);
          const glm::vec3 ng = L.geometricNormal[k];
          Rng rng(mix64(uint64_t(settings.seed) * 0x100000001b3ULL ^ mix64(uint64_t(partIndex) << 40 ^ k)));
          glm::vec3 vec[3] = {glm::vec3(0.0f), glm::vec3(0.0f), glm::vec3(0.0f)};
          glm::vec3 uni(0.0f);
          for (int s = 0; s < samples; ++s) {
            float u1 = rng.uniform(), u2 = rng.uniform();
            if (s < strata * strata) {  // stratified over the disk, jittered
              u1 = (float(s % strata) + u1) / float(strata);
              u2 = (float(s / strata) + u2) / float(strata);
            }
            glm::vec3 dir = cosineDirection(nShade, u1, u2);
            if (glm::dot(dir, ng) <= 0.0f) continue;  // below the surface: the bump shadows itself
            localRays += uint64_t(tracePath(rays, L.position[k] + ng * eps, dir, eps, bounces, albedo, rng, -1,
                                            glm::vec3(1.0f), vec, uni));
          }
          float* o = &irr[k * 12];
          const float w = 1.0f / float(samples);  // E / pi: cosine-weighted estimator, pdf = cos / pi
          for (int c = 0; c < 3; ++c) {
            o[3 * c] = vec[c].x * w;
            o[3 * c + 1] = vec[c].y * w;
            o[3 * c + 2] = vec[c].z * w;
          }
          o[9] = uni.x * w;
          o[10] = uni.y * w;
          o[11] = uni.z * w;
        }
        rayCount += localRays;
      },
      report1);

  // ---- 2. subsurface: gather each channel's profile over the texels around (world distance) ----
  std::vector<float> gathered(texels * 12, 0.0f);
  const double texelSize = std::max(out.texelWorldSize, 1e-9);
  int window[3];
  for (int c = 0; c < 3; ++c) {
    // Texels with profile weight: 95 % of the profile (the rest renormalised away); a profile
    // narrower than a quarter texel is a delta at this resolution.
    window[c] = profile[c].d > 0.25 * texelSize ? int(std::ceil(profile[c].radiusFor(0.95) / texelSize)) : 0;
    window[c] = std::min(window[c], 48);
  }
  auto report2 = [&](int done) {
    if (progress && (done == N || std::chrono::steady_clock::now() - lastReport > std::chrono::milliseconds(100))) {
      lastReport = std::chrono::steady_clock::now();
      progress(0.9 + 0.08 * double(done) / N, rayCount.load());
    }
  };
  parallelRows(
      N, threads, cancel,
      [&](int y) {
        for (int x = 0; x < N; ++x) {
          const size_t k = L.index(x, y);
          if (L.prim[k] < 0) continue;
          float* g = &gathered[k * 12];
          for (int c = 0; c < 3; ++c) {
            const int W = window[c];
            if (W == 0) {
              for (int j = 0; j < 3; ++j) g[3 * c + j] = irr[k * 12 + 3 * c + j];
              g[9 + c] = irr[k * 12 + 9 + c];
              continue;
            }
            // The texel's own footprint as a disk of equal area: the profile's 1/r core, exactly.
            const double self = profile[c].selfWeight(std::sqrt(L.area[k] / kPi));
            double wsum = self, v0 = self * irr[k * 12 + 3 * c], v1 = self * irr[k * 12 + 3 * c + 1],
                   v2 = self * irr[k * 12 + 3 * c + 2], u = self * irr[k * 12 + 9 + c];
            const glm::vec3 pk = L.position[k];
            for (int yy = std::max(0, y - W); yy <= std::min(N - 1, y + W); ++yy)
              for (int xx = std::max(0, x - W); xx <= std::min(N - 1, x + W); ++xx) {
                const size_t j = L.index(xx, yy);
                if (j == k || L.prim[j] < 0) continue;
                const double r = glm::length(L.position[j] - pk);
                const double w = profile[c].eval(r) * L.area[j];
                if (w <= 0.0) continue;
                wsum += w;
                v0 += w * irr[j * 12 + 3 * c];
                v1 += w * irr[j * 12 + 3 * c + 1];
                v2 += w * irr[j * 12 + 3 * c + 2];
                u += w * irr[j * 12 + 9 + c];
              }
            g[3 * c] = float(v0 / wsum);
            g[3 * c + 1] = float(v1 / wsum);
            g[3 * c + 2] = float(v2 / wsum);
            g[9 + c] = float(u / wsum);
          }
        }
      },
      report2);
  irr.clear();
  irr.shrink_to_fit();

  // ---- 3. the maps: normals per channel (tangent space), specular, uniform; dilated ----
  const int kCh = 3 * 4 + 3;  // 4 encoded normals + uniform
  std::vector<float> maps(texels * kCh, 0.0f);
  for (size_t k = 0; k < texels; ++k) {
    float* m = &maps[k * kCh];
    for (int i = 0; i < 4; ++i) m[3 * i] = m[3 * i + 1] = 0.5f, m[3 * i + 2] = 1.0f;
    if (L.prim[k] < 0) continue;
    const glm::vec3 n = L.normal[k], t = L.tangent[k], b = glm::cross(n, t) * L.bitangentSign[k];
    const float* g = &gathered[k * 12];
    for (int c = 0; c < 3; ++c) {
      glm::vec3 v(g[3 * c], g[3 * c + 1], g[3 * c + 2]);
      // 2 I_i / I_c - 1 = v / I_c: normalise v (Ma et al. 2007); no light at all keeps the geometry.
      glm::vec3 nt = glm::length(v) > 1e-8f ? glm::normalize(glm::vec3(glm::dot(v, t), glm::dot(v, b), glm::dot(v, n)))
                                            : glm::vec3(0, 0, 1);
      m[3 * c] = 0.5f + 0.5f * nt.x;
      m[3 * c + 1] = 0.5f + 0.5f * nt.y;
      m[3 * c + 2] = 0.5f + 0.5f * nt.z;
    }
    const glm::vec3 st = specTangent[k];
    m[9] = 0.5f + 0.5f * st.x;
    m[10] = 0.5f + 0.5f * st.y;
    m[11] = 0.5f + 0.5f * st.z;
    for (int c = 0; c < 3; ++c) m[12 + c] = ownAlbedo[c] * g[9 + c];  // E/pi times albedo: radiance under P_c = 1
  }
  std::vector<char> filled(texels, 0);
  for (size_t k = 0; k < texels; ++k) filled[k] = L.prim[k] >= 0;
  dilate(maps, kCh, N, filled, settings.gutter);

  auto image = [&](int first) {
    Image im(N, N, 3);
    for (size_t k = 0; k < texels; ++k)
      for (int c = 0; c < 3; ++c) im.pixels[k * 3 + c] = maps[k * kCh + first + c];
    return im;
  };
  for (int c = 0; c < 3; ++c) out.normalDiffuse[c] = image(3 * c);
  out.normalSpecular = image(9);
  out.uniform = image(12);
  out.rays = rayCount.load();
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (progress) progress(1.0, out.rays);
  return out;
}

}  // namespace eyetooth
