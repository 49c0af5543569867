// The path tracer's surfaces (render/offline/path_tracer.h): what a hit is made of, the
// physical mode's BRDF (Lambert plus the spec's normalized Blinn-Phong lobes as a true BRDF,
// Fresnel on h.v) and the spec mode's environment lobes, with their sampling and pdfs.
#pragma once
#include <algorithm>
#include <glm/glm.hpp>
#include <limits>
#include <vector>

#include "render/offline/sampling.h"

#include "shaders/common_constants.h"

namespace eyetooth {
class Look;
namespace pathtrace {

using glm::dvec3;
using sampling::Rng;
using sampling::kInf;
using sampling::kPi;

inline double luminance(const dvec3& c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }
inline double maxOf(const dvec3& c) { return std::max({c.r, c.g, c.b}); }
// Veach's power heuristic for two strategies' pdfs.
inline double powerHeuristic(double a, double b) { return a * a / std::max(a * a + b * b, 1e-300); }

// What a surface point is made of.
struct Material {
  enum class Kind { Surface, Dielectric, ThinCoat } kind = Kind::Surface;
  int materialId = ET_MATERIAL_GENERIC;
  dvec3 albedo{0.5};
  double specAlbedo = 0.0, k1 = 50.0, k2 = 50.0, mix = 0.0, ior = 1.4;
  bool scatters = false;
  int profile = -1;          // index into Impl::profiles
  int part = -1;             // mesh part (subsurface probes stay on it); -1 analytic
  int eye = -1;              // analytic eyes: which
  bool insideEye = false;    // the iris plane: lit only through the cornea
};


// The spec mode's environment lobes at a point (the raster's D = alpha_d E_d(n) and
// S = alpha_s E_k(r) F(n.v), spec 1.2.1 and 1.3.1) as a sampling distribution: value x cos and pdf.
struct SpecLobes {
  dvec3 n, r, albedo;
  double pSpec = 0.0, specWeight = 0.0, k1 = 1.0, k2 = 1.0, mix = 0.0;  // k: E_k's Phong exponents k/4
  static double phong(double k, double c) { return c > 0.0 ? (k + 1.0) / (2.0 * kPi) * std::pow(c, k) : 0.0; }
  double specPdf(const dvec3& wi) const {
    const double c = glm::dot(r, wi);
    return (1.0 - mix) * phong(k1, c) + mix * phong(k2, c);
  }
  dvec3 eval(const dvec3& wi, double& pdf) const {
    const double cosN = std::max(0.0, glm::dot(n, wi));
    pdf = (1.0 - pSpec) * cosN / kPi + pSpec * specPdf(wi);
    return albedo * (cosN / kPi) + dvec3(specWeight * specPdf(wi));
  }
  bool sample(Rng& rng, dvec3& wi, dvec3& weight, double& pdf) const {
    if (rng.uniform() < pSpec) {
      const double k = rng.uniform() < mix ? k2 : k1;
      const double c = std::pow(double(rng.uniform()), 1.0 / (k + 1.0));
      const double sn = std::sqrt(std::max(0.0, 1.0 - c * c)), ph = 2.0 * kPi * rng.uniform();
      dvec3 t, b;
      sampling::frame(r, t, b);
      wi = glm::normalize(t * (sn * std::cos(ph)) + b * (sn * std::sin(ph)) + r * c);
    } else {
      const sampling::Rng::Pair u = rng.uniform2();
      wi = sampling::cosineDirection(n, double(u.a), double(u.b));
    }
    const dvec3 f = eval(wi, pdf);
    if (pdf <= 0.0) return false;
    weight = f / pdf;
    return maxOf(weight) > 0.0;
  }
};

// The surface's BRDF: Lambert albedo / pi plus the spec's lobes (Blinn-Phong normalized,
// two exponents mixed), Fresnel on h.v (physical) — times cos(n.l). `diffuseOnly`: the
// exit point of a subsurface path (albedo already applied: f = 1 / pi).
double specularF(const Material& m, const dvec3& n, const dvec3& wo, const dvec3& wi);
// pdf of the Blinn-Phong half-vector sampling of direction wi (solid angle).
double specularPdf(const Material& m, const dvec3& n, const dvec3& wo, const dvec3& wi);
dvec3 sampleSpecular(const Material& m, const dvec3& n, const dvec3& wo, double u0, double u1, double u2);
double specularWeight(const Material& m, const dvec3& n, const dvec3& wo);
double chooseSpecular(const Material& m, const dvec3& n, const dvec3& wo, bool diffuseLobe);
SpecLobes specLobes(const Material& m, const dvec3& n, const dvec3& wo);

}  // namespace pathtrace
}  // namespace eyetooth
