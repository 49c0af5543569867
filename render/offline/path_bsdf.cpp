#include "render/offline/path_bsdf.h"

#include <algorithm>
#include <cmath>

#include "render/core/shading.h"

namespace eyetooth::pathtrace {

// The surface's BRDF: Lambert albedo / pi plus the spec's lobes (Blinn-Phong normalized,
// two exponents mixed), Fresnel on h.v (physical) — times cos(n.l). `diffuseOnly`: the
// exit point of a subsurface path (albedo already applied: f = 1 / pi).
double specularF(const Material& m, const dvec3& n, const dvec3& wo, const dvec3& wi) {
  const dvec3 hv = glm::normalize(wo + wi);
  const double nh = std::max(0.0, glm::dot(n, hv));
  const double lobe = (1.0 - m.mix) * shading::blinnPhongNormalization(m.k1) * std::pow(nh, m.k1) +
                      m.mix * shading::blinnPhongNormalization(m.k2) * std::pow(nh, m.k2);
  return m.specAlbedo * lobe * shading::fresnel(m.ior, glm::dot(hv, wo));
}

// pdf of the Blinn-Phong half-vector sampling of direction wi (solid angle).
double specularPdf(const Material& m, const dvec3& n, const dvec3& wo, const dvec3& wi) {
  const dvec3 hv = glm::normalize(wo + wi);
  const double nh = std::max(0.0, glm::dot(n, hv)), vh = std::max(1e-9, glm::dot(wo, hv));
  auto ph = [&](double k) { return (k + 1.0) / (2.0 * kPi) * std::pow(nh, k); };
  return ((1.0 - m.mix) * ph(m.k1) + m.mix * ph(m.k2)) / (4.0 * vh);
}

dvec3 sampleSpecular(const Material& m, const dvec3& n, const dvec3& wo, double u0, double u1, double u2) {
  const double k = u0 < m.mix ? m.k2 : m.k1;
  const double cosH = std::pow(u1, 1.0 / (k + 1.0)), sinH = std::sqrt(std::max(0.0, 1.0 - cosH * cosH));
  const double phi = 2.0 * kPi * u2;
  dvec3 t, b;
  sampling::frame(n, t, b);
  const dvec3 hv = glm::normalize(t * (sinH * std::cos(phi)) + b * (sinH * std::sin(phi)) + n * cosH);
  return glm::reflect(-wo, hv);
}

double specularWeight(const Material& m, const dvec3& n, const dvec3& wo) {
  return m.specAlbedo * shading::fresnel(m.ior, glm::dot(n, wo));
}

double chooseSpecular(const Material& m, const dvec3& n, const dvec3& wo, bool diffuseLobe) {
  if (m.specAlbedo <= 0.0) return 0.0;
  if (!diffuseLobe) return 1.0;
  const double s = specularWeight(m, n, wo), d = luminance(m.albedo);
  return std::clamp(s / std::max(s + d, 1e-9), 0.1, 0.9);
}


SpecLobes specLobes(const Material& m, const dvec3& n, const dvec3& wo) {
  SpecLobes s;
  s.n = n;
  s.r = glm::reflect(-wo, n);
  s.albedo = m.albedo;
  s.specWeight = m.specAlbedo * shading::fresnel(m.ior, glm::dot(n, wo));
  s.k1 = m.k1 / 4.0;
  s.k2 = m.k2 / 4.0;
  s.mix = m.mix;
  const double d = luminance(m.albedo);
  s.pSpec = s.specWeight <= 0.0 ? 0.0 : d <= 0.0 ? 1.0 : std::clamp(s.specWeight / (s.specWeight + d), 0.1, 0.9);
  return s;
}


}  // namespace eyetooth::pathtrace
