// The spec's shading formulas on the CPU, in double precision. These are the
// oracle for the GLSL in shaders/common_brdf.glsl (same names, same clamps).
// Chiang & Fyffe 2010, "Realistic Real-Time Rendering of Eyes and Teeth".
#pragma once
#include <glm/glm.hpp>

namespace eyetooth::shading {

constexpr double kPi = 3.14159265358979323846;

// Soft shadow terminator (spec 1.2.1): exp(-θ²/2 - θ⁶/10), θ = acos(n·l) ∈ [0, π].
// 1 at θ = 0, exp(-π²/8 - π⁶/640) ≈ 0.0654 at θ = π/2, ≈ 0 at θ = π.
inline double softTerminator(double nDotL) {
  const double theta = std::acos(glm::clamp(nDotL, -1.0, 1.0));
  const double t2 = theta * theta;
  return std::exp(-0.5 * t2 - 0.1 * t2 * t2 * t2);
}

inline double lambert(double nDotL) { return std::max(0.0, nDotL); }

// Normalization of the spec's Blinn-Phong lobe (spec 1.3.1):
// (k+2)(k+4) / (8π (2^(-k/2) + k)).
inline double blinnPhongNormalization(double k) {
  return (k + 2.0) * (k + 4.0) / (8.0 * kPi * (std::pow(2.0, -k / 2.0) + k));
}

// Schlick Fresnel as written in the spec: ((i-1)² + 4i(1 - max(0, n·v))⁵) / (i+1)².
// At normal incidence ((i-1)/(i+1))²; at grazing incidence (n·v = 0) exactly 1.
inline double fresnel(double ior, double nDotV) {
  const double c = 1.0 - std::max(0.0, nDotV);
  const double c5 = c * c * c * c * c;
  return ((ior - 1.0) * (ior - 1.0) + 4.0 * ior * c5) / ((ior + 1.0) * (ior + 1.0));
}

// Specular lobe value S/α_s for unit vectors (spec 1.3.1). The spec's S has no
// cosine factor; it is zero where the light is below the geometric horizon
// (n_g·l <= 0) so back faces never catch highlights.
// physical (shading.light_specular = physical): the lobe as a BRDF under a light of irradiance
// pi E, the diffuse term's units: times pi max(0, n_s.l).
inline double specular(const glm::dvec3& ns, const glm::dvec3& ng, const glm::dvec3& l,
                       const glm::dvec3& v, double k, double ior, bool physical = false) {
  if (glm::dot(ng, l) <= 0.0) return 0.0;
  const glm::dvec3 h = glm::normalize(l + v);
  const double s = blinnPhongNormalization(k) * std::pow(std::max(0.0, glm::dot(ns, h)), k) *
                   fresnel(ior, glm::dot(ns, v));
  return physical ? s * kPi * std::max(0.0, glm::dot(ns, l)) : s;
}

// Subsurface-scattering diffuse normals (spec 1.2.4); GLSL: shaders/eye.frag, teeth.frag.
// Sclera: normalize(w·n_f + (1 − w)·n_g), w = 0.1, n_f the face front.
inline glm::dvec3 scleraDiffuseNormal(const glm::dvec3& nf, const glm::dvec3& ng, double w) {
  return glm::normalize(w * nf + (1.0 - w) * ng);
}
// Teeth: normalize(w·n_c + (1 − w)·n_g), w = 0.9, n_c the fitted cylinder's outward normal.
inline glm::dvec3 teethDiffuseNormal(const glm::dvec3& nc, const glm::dvec3& ng, double w) {
  return glm::normalize(w * nc + (1.0 - w) * ng);
}

// ACES filmic curve fit (Narkowicz 2015, "ACES Filmic Tone Mapping Curve").
inline double filmic(double x) {
  x = std::max(0.0, x);
  return glm::clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

// IEC 61966-2-1 sRGB encoding of a linear value in [0,1].
inline double srgbEncode(double x) {
  x = glm::clamp(x, 0.0, 1.0);
  return x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055;
}

// Its inverse: the linear value of an sRGB-encoded one in [0,1].
inline double srgbDecode(double v) {
  v = glm::clamp(v, 0.0, 1.0);
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

}  // namespace eyetooth::shading
