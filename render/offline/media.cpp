#include "render/offline/media.h"

#include <algorithm>
#include <cmath>

#include "render/core/params.h"
#include "render/core/skin_color.h"

namespace eyetooth {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Haemoglobin-rich mucosa (gingiva, tongue): the dermis of skin_color.cpp's model with a higher
// blood fraction and no melanin layer (oral epithelium is unpigmented in most people).
Medium mucosa(const char* name) {
  SkinPigments p;
  p.melanin = 0.0;
  p.melaninBlend = 0.5;
  p.haemoglobin = 0.08;
  p.oxygenation = 0.8;
  const SkinOptics o = skinOptics(p);
  Medium m;
  m.name = name;
  m.scatters = true;
  m.absorption = o.dermisAbsorption;
  m.reducedScattering = o.reducedScattering;
  m.ior = 1.4;
  m.source = "dermis model of skin_color.cpp (Jacques 1998, Prahl 1999) at blood fraction 0.08, no melanin";
  return m;
}

}  // namespace

Medium mediumFor(ShadingModel model, const Look& look) {
  Medium m;
  switch (model) {
    case ShadingModel::Skin: {
      // One homogeneous layer standing for epidermis over dermis: the dermis's absorption plus
      // the epidermis's weighted by its share of a ~1 mm diffusion depth (the thin epidermis
      // tints the light that passes it twice; its colour is already in the albedo).
      const SkinOptics o = skinOptics(skinPigments(look));
      const double share = std::min(1.0, o.epidermisThicknessMm / 1.0);
      m.name = "skin";
      m.scatters = true;
      m.absorption = o.dermisAbsorption * (1.0 - share) + o.epidermisAbsorption * share;
      m.reducedScattering = o.reducedScattering;
      m.ior = look.f(P::skin_ior);
      m.source = "skinOptics() (Donner & Jensen 2006 chromophores; Jacques 2013 scattering)";
      return m;
    }
    case ShadingModel::Teeth:
      // Dentin carries the diffuse light of a tooth; enamel (1-2 mm, sigma_s' ~0.2-0.7 mm^-1) is a
      // clear, weakly scattering cover. Fried et al. 1995 (Appl. Opt. 34(7)) at 543 / 632 nm:
      // dentin mu_s 280 / 260 cm^-1, g 0.93 -> sigma_s' ~2.0 / 1.8 mm^-1, mu_a ~0.3-0.4 mm^-1;
      // 460 nm extrapolated (scattering rising as lambda^-1, more absorption: dentin is yellow).
      m.name = "dentin";
      m.scatters = true;
      m.absorption = {0.30, 0.33, 0.55};
      m.reducedScattering = {1.8, 2.0, 2.3};
      m.ior = look.f(P::teeth_ior);
      m.source = "Fried et al. 1995 (dentin at 543/632 nm; 460 nm extrapolated)";
      return m;
    case ShadingModel::Gums:
      m = mucosa("gingiva");
      return m;
    case ShadingModel::Tongue:
      m = mucosa("tongue");
      return m;
    case ShadingModel::Sclera:
      // Bashkatov et al. 2010 (sclera, 400-700 nm): mu_s' roughly 2.5-4 mm^-1 falling with
      // wavelength, mu_a ~0.05-0.2 mm^-1 (blood and pigment rise towards blue).
      m.name = "sclera";
      m.scatters = true;
      m.absorption = {0.05, 0.08, 0.15};
      m.reducedScattering = {2.6, 3.0, 3.6};
      m.ior = look.f(P::sclera_ior);
      m.source = "Bashkatov et al. 2010 (human sclera, visible range), rounded";
      return m;
    default:
      m.name = "opaque";
      m.scatters = false;
      m.source = "no subsurface transport (iris stroma and generic surfaces: Lambertian)";
      return m;
  }
}

glm::dvec3 diffuseMeanFreePath(const Medium& m) {
  glm::dvec3 out(0.0);
  for (int c = 0; c < 3; ++c) {
    const double sa = std::max(m.absorption[c], 1e-6), st = sa + m.reducedScattering[c];
    out[c] = 1.0 / std::sqrt(3.0 * sa * st);
  }
  return out;
}

glm::dvec3 diffusionAlbedo(const Medium& m) {
  const double eta = m.ior;
  const double fdr = -1.440 / (eta * eta) + 0.710 / eta + 0.668 + 0.0636 * eta;
  const double A = (1.0 + fdr) / (1.0 - fdr);
  glm::dvec3 out(0.0);
  for (int c = 0; c < 3; ++c) {
    const double st = m.absorption[c] + m.reducedScattering[c];
    const double a = st > 0.0 ? m.reducedScattering[c] / st : 0.0;
    const double s = std::sqrt(3.0 * (1.0 - a));
    out[c] = 0.5 * a * (1.0 + std::exp(-4.0 / 3.0 * A * s)) * std::exp(-s);
  }
  return out;
}

DiffusionProfile DiffusionProfile::fromMedium(double meanFreePathMm, double albedo, double scale) {
  DiffusionProfile p;
  const double s = 1.9 - albedo + 3.5 * (albedo - 0.8) * (albedo - 0.8);
  p.d = std::max(0.0, meanFreePathMm / s * scale);
  return p;
}

double DiffusionProfile::eval(double r) const {
  if (d <= 0.0) return 0.0;
  r = std::max(r, 1e-6 * d);
  return (std::exp(-r / d) + std::exp(-r / (3.0 * d))) / (8.0 * kPi * d * r);
}

double DiffusionProfile::cdf(double r) const {
  if (d <= 0.0) return 1.0;
  return 1.0 - 0.25 * std::exp(-r / d) - 0.75 * std::exp(-r / (3.0 * d));
}

double DiffusionProfile::radiusFor(double fraction) const {
  if (d <= 0.0) return 0.0;
  double lo = 0.0, hi = 60.0 * d;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (cdf(mid) < fraction ? lo : hi) = mid;
  }
  return hi;
}

}  // namespace eyetooth
