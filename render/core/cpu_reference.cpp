#include "render/core/cpu_reference.h"

#include <cmath>
#include <memory>

#include "render/core/camera.h"
#include "render/core/environment.h"
#include "render/core/material_constants.h"
#include "render/core/skin_color.h"
#include "render/core/params.h"
#include "render/core/shading.h"

namespace eyetooth {

namespace {

// Light i's direction towards p's light and irradiance (common_lights.glsl sampleLight).
bool lightAt(const Look& look, const LightParams& L, const glm::dvec3& p, glm::dvec3& l, glm::dvec3& e) {
  if (!look.b(L.enabled)) return false;
  const glm::dvec3 pos(look.v3(L.position));
  e = glm::dvec3(look.v3(L.color)) * double(look.f(L.intensity));
  if (look.i(L.type) == 1) {  // point
    const glm::dvec3 d = pos - p;
    const double d2 = std::max(glm::dot(d, d), 1e-12);
    l = d / std::sqrt(d2);
    e /= d2;
  } else {
    l = glm::normalize(pos);
  }
  return true;
}

}  // namespace

glm::dvec3 skinRegionTintAt(const Look& look, const glm::dvec2& uv) {
  return skinRegionTint(materialConstants(look, "skin"), uv);
}

double skinRegionMask(const SkinRegion& r, const glm::dvec2& q) {
  const glm::dvec2 d = (q - glm::dvec2(r.centre)) / glm::dvec2(r.radius);
  const double e = glm::clamp((glm::length(d) - r.inner) / (1.0 - r.inner), 0.0, 1.0);
  return 1.0 - e * e * (3.0 - 2.0 * e);
}

glm::dvec3 skinRegionTint(const MaterialConstants& c, const glm::dvec2& uv) {
  glm::dvec3 t(1.0);
  if (c.regionStrength <= 0.0f || c.regionTints.size() != skinRegions().size()) return t;
  const glm::dvec2 q(uv.x, 1.0 - uv.y);
  for (size_t i = 0; i < skinRegions().size(); ++i) {
    const double m = skinRegionMask(skinRegions()[i], q);
    t *= glm::max(glm::dvec3(0.0), glm::mix(glm::dvec3(1.0), glm::dvec3(c.regionTints[i]), double(c.regionStrength) * m));
  }
  return t;
}

glm::dvec3 shadeSkinPoint(const Look& look, const SkinPoint& s, const ReferenceOptions& options) {
  const MaterialConstants c = materialConstants(look, "skin");
  const glm::dvec3 albedo = glm::dvec3(c.albedo) * skinRegionTintAt(look, s.uv);
  const double w = c.specularMix, ior = c.ior, k1 = c.specularExponent, k2 = c.specularExponent2;
  const bool lambertModel = look.i(P::shading_diffuse_model) == 1;
  const bool physicalSpec = look.i(P::shading_light_specular) == 1;
  auto term = [&](double nl) { return lambertModel ? shading::lambert(nl) : shading::softTerminator(nl); };
  glm::dvec3 out(0.0);
  for (const LightParams& L : kLightParams) {
    glm::dvec3 l, e;
    if (!lightAt(look, L, s.p, l, e)) continue;
    if (options.diffuse)
      out += e * albedo * glm::dvec3(term(glm::dot(s.nd[0], l)), term(glm::dot(s.nd[1], l)), term(glm::dot(s.nd[2], l)));
    if (options.specular)
      out += e * double(c.specularAlbedo) *
             ((1.0 - w) * shading::specular(s.ns, s.ng, l, s.v, k1, ior, physicalSpec) +
              w * shading::specular(s.ns, s.ng, l, s.v, k2, ior, physicalSpec));
  }
  if (look.b(P::env_enabled) && options.environment) {
    const double rot = look.f(P::env_rotation), scale = std::exp2(double(look.f(P::env_intensity)));
    const EnvironmentReference& env = *options.environment;
    if (options.diffuse)
      for (int ch = 0; ch < 3; ++ch) out[ch] += scale * albedo[ch] * env.diffuse(worldToEnvironment(s.nd[ch], rot))[ch];
    if (options.specular) {
      const glm::dvec3 r = worldToEnvironment(2.0 * glm::dot(s.ns, s.v) * s.ns - s.v, rot);
      out += scale * double(c.specularAlbedo) * ((1.0 - w) * env.specular(r, k1) + w * env.specular(r, k2)) *
             shading::fresnel(ior, glm::dot(s.ns, s.v));
    }
  }
  return out;
}

EnvironmentReference::EnvironmentReference(const Image& img) {
  auto finish = [](Level& L) {
    L.solidAngle.resize(L.h); L.cosT.resize(L.h); L.sinT.resize(L.h); L.theta.resize(L.h);
    L.cosP.resize(L.w); L.sinP.resize(L.w);
    for (int y = 0; y < L.h; ++y) {
      const double t0 = y * shading::kPi / L.h, t1 = (y + 1) * shading::kPi / L.h, t = 0.5 * (t0 + t1);
      L.solidAngle[y] = 2.0 * shading::kPi / L.w * (std::cos(t0) - std::cos(t1));
      L.theta[y] = t; L.cosT[y] = std::cos(t); L.sinT[y] = std::sin(t);
    }
    for (int x = 0; x < L.w; ++x) {
      const double phi = ((x + 0.5) / L.w - 0.5) * 2.0 * shading::kPi;  // environment.h convention
      L.cosP[x] = std::cos(phi); L.sinP[x] = std::sin(phi);
    }
  };
  Level base;
  base.w = img.width; base.h = img.height;
  base.radiance.resize(size_t(img.width) * img.height);
  for (size_t p = 0; p < base.radiance.size(); ++p)
    base.radiance[p] = glm::dvec3(img.pixels[p * img.channels], img.pixels[p * img.channels + 1],
                                  img.pixels[p * img.channels + 2]);
  finish(base);
  levels_.push_back(std::move(base));
  while (levels_.back().h >= 16 && levels_.back().w % 2 == 0 && levels_.back().h % 2 == 0) {
    const Level& f = levels_.back();
    Level c;
    c.w = f.w / 2; c.h = f.h / 2;
    c.radiance.resize(size_t(c.w) * c.h);
    for (int y = 0; y < c.h; ++y)
      for (int x = 0; x < c.w; ++x) {
        glm::dvec3 sum(0.0);
        double area = 0.0;
        for (int dy = 0; dy < 2; ++dy)
          for (int dx = 0; dx < 2; ++dx) {
            const double a = f.solidAngle[2 * y + dy];
            sum += a * f.radiance[size_t(2 * y + dy) * f.w + 2 * x + dx];
            area += a;
          }
        c.radiance[size_t(y) * c.w + x] = sum / area;
      }
    finish(c);
    levels_.push_back(std::move(c));
  }
}

glm::dvec3 EnvironmentReference::lobe(const glm::dvec3& dirIn, double n) const {
  const glm::dvec3 d = glm::normalize(dirIn);
  const double sigma = 1.0 / std::sqrt(std::max(n, 1.0));
  const double maxTexel = std::min(sigma / 4.0, shading::kPi / 128.0);
  size_t li = 0;
  while (li + 1 < levels_.size() && shading::kPi / levels_[li + 1].h <= maxTexel) ++li;
  const Level& L = levels_[li];
  // Texels where the lobe is below 1e-6 of its peak are skipped (whole rows by latitude).
  const double cmin = std::exp(std::log(1e-6) / std::max(n, 1e-3));
  const double thetaC = std::acos(glm::clamp(cmin, 0.0, 1.0)) + shading::kPi / L.h;
  const double thetaD = std::acos(glm::clamp(d.y, -1.0, 1.0));
  const int y0 = std::max(0, int(std::floor((thetaD - thetaC) / shading::kPi * L.h)));
  const int y1 = std::min(L.h - 1, int(std::ceil((thetaD + thetaC) / shading::kPi * L.h)));
  glm::dvec3 sum(0.0);
  double wsum = 0.0;
  for (int y = y0; y <= y1; ++y) {
    const double st = L.sinT[y], ct = L.cosT[y], dy = d.y * ct;
    const glm::dvec3* row = &L.radiance[size_t(y) * L.w];
    glm::dvec3 rowSum(0.0);
    double rowW = 0.0;
    for (int x = 0; x < L.w; ++x) {
      // w = (sin t sin p, cos t, -sin t cos p)
      const double c = st * (d.x * L.sinP[x] - d.z * L.cosP[x]) + dy;
      if (c <= cmin) continue;
      const double w = n == 1.0 ? c : std::pow(c, n);
      rowSum += w * row[x];
      rowW += w;
    }
    sum += L.solidAngle[y] * rowSum;
    wsum += L.solidAngle[y] * rowW;
  }
  return wsum > 0.0 ? sum / wsum : glm::dvec3(0.0);
}

glm::dvec3 shadeReferencePoint(const Look& look, const glm::dvec3& p, const glm::dvec3& ng, const glm::dvec3& v,
                               const ReferenceOptions& options) {
  const glm::dvec3 albedo(look.v3(P::surface_diffuse_albedo));
  const double specAlbedo = look.f(P::surface_specular_albedo);
  const double k = look.f(P::surface_specular_exponent);
  const double ior = look.f(P::surface_ior);
  const bool lambertModel = look.i(P::shading_diffuse_model) == 1;
  const bool physicalSpec = look.i(P::shading_light_specular) == 1;
  glm::dvec3 c(0.0);
  for (const LightParams& L : kLightParams) {
    glm::dvec3 l, e;
    if (!lightAt(look, L, p, l, e)) continue;
    const double nl = glm::dot(ng, l);
    glm::dvec3 contrib(0.0);
    if (options.diffuse) contrib += albedo * (lambertModel ? shading::lambert(nl) : shading::softTerminator(nl));
    if (options.specular) contrib += glm::dvec3(specAlbedo * shading::specular(ng, ng, l, v, k, ior, physicalSpec));
    c += e * contrib;
  }
  if (look.b(P::env_enabled) && options.environment) {
    // D = alpha_d E_d(n_d) (spec 1.2.1), S = alpha_s E_k(2(n.v)n - v) F (spec 1.3.1).
    const double rot = look.f(P::env_rotation), scale = std::exp2(double(look.f(P::env_intensity)));
    const EnvironmentReference& env = *options.environment;
    if (options.diffuse) c += scale * albedo * env.diffuse(worldToEnvironment(ng, rot));
    if (options.specular) {
      const glm::dvec3 r = 2.0 * glm::dot(ng, v) * ng - v;
      c += scale * specAlbedo * env.specular(worldToEnvironment(r, rot), k) * shading::fresnel(ior, glm::dot(ng, v));
    }
  }
  return c;
}

Image renderReferenceSphere(const Look& look, int width, int height, const ReferenceOptions& optionsIn) {
  ReferenceOptions options = optionsIn;
  std::unique_ptr<EnvironmentReference> ownEnv;
  if (look.b(P::env_enabled) && !options.environment) {
    ownEnv = std::make_unique<EnvironmentReference>(loadLookEnvironment(look).equirect);
    options.environment = ownEnv.get();
  }
  const Camera cam = Camera::fromLook(look);
  const double exposure = std::exp2(double(look.f(P::post_exposure)));
  const glm::dvec3 bg(look.v3(P::background_color));
  Image img(width, height, 4);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      glm::dvec3 o, d;
      cam.primaryRay(x + 0.5, y + 0.5, width, height, o, d);
      float* px = img.at(x, y);
      // |o + t d|² = 1
      const double b = glm::dot(o, d), c = glm::dot(o, o) - 1.0, disc = b * b - c;
      if (disc < 0.0) {
        px[0] = float(bg.r * exposure); px[1] = float(bg.g * exposure); px[2] = float(bg.b * exposure); px[3] = 0.0f;
        continue;
      }
      const double t = -b - std::sqrt(disc);
      const glm::dvec3 p = o + t * d, n = glm::normalize(p), v = -d;
      const glm::dvec3 rgb = shadeReferencePoint(look, p, n, v, options) * exposure;
      px[0] = float(rgb.r); px[1] = float(rgb.g); px[2] = float(rgb.b); px[3] = 1.0f;
    }
  return img;
}

}  // namespace eyetooth
