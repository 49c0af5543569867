#include "render/core/skin_color.h"

#include <cmath>

#include "render/core/params.h"
#include "shaders/common_constants.h"

namespace eyetooth {

namespace {

// Molar extinction of haemoglobin at kSkinWavelengthsNm, cm^-1/M (Prahl 1999, "Tabulated
// molar extinction coefficient for hemoglobin in water", omlc.org/spectra/hemoglobin).
constexpr double kOxyHbExtinction[3] = {1506.0, 43016.0, 44480.0};
constexpr double kDeoxyHbExtinction[3] = {9443.6, 53412.0, 23388.8};
// Whole blood: 150 g/L of haemoglobin, 64 500 g/mol (Prahl 1999; Jacques 1998).
constexpr double kBloodHbGramsPerLitre = 150.0, kHbGramsPerMole = 64500.0;

// sigma_a of melanosomes, mm^-1, lambda in nm: eumelanin 6.6e11 lambda^-3.33 cm^-1 (Jacques
// 1998, "Skin optics", omlc.org/news/jan98/skinoptics.html; Donner & Jensen 2006 eq. 2) and
// pheomelanin 2.9e14 lambda^-4.75 (Donner & Jensen 2006 eq. 3).
double eumelaninAbsorption(double nm) { return 6.6e10 * std::pow(nm, -3.33); }
double pheomelaninAbsorption(double nm) { return 2.9e14 * std::pow(nm, -4.75); }
// Bloodless, melanin-free tissue, mm^-1 (Jacques 1998; Donner & Jensen 2006 eq. 4).
double baselineAbsorption(double nm) { return 0.0244 + 8.53 * std::exp(-(nm - 154.0) / 66.2); }
// Whole blood, mm^-1: ln(10) epsilon c with c = 150/64500 mol/L, /10 for cm -> mm.
double bloodAbsorption(int channel, double oxygenation) {
  const double eps = oxygenation * kOxyHbExtinction[channel] + (1.0 - oxygenation) * kDeoxyHbExtinction[channel];
  return std::log(10.0) * eps * kBloodHbGramsPerLitre / kHbGramsPerMole / 10.0;
}
// Reduced scattering of skin, mm^-1: 4.6 (lambda / 500 nm)^-1.421 (Jacques 2013, "Optical
// properties of biological tissues: a review", Table 2, skin).
double skinReducedScattering(double nm) { return 4.6 * std::pow(nm / 500.0, -1.421); }

// Kubelka-Munk coefficients from transport coefficients: K = 2 sigma_a, S = 3/4 sigma_s'
// (van Gemert et al. 1987, "A synthesis of light-tissue interaction", diffuse limit).
struct KM { double a, b, S; };
KM kubelkaMunk(double sigmaA, double sigmaSp) {
  const double K = 2.0 * sigmaA, S = 0.75 * sigmaSp, a = (S + K) / S;
  return {a, std::sqrt(a * a - 1.0), S};
}

double clamp01(double x) { return x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x); }

}  // namespace

SkinPigments skinPigments(const Look& look) {
  SkinPigments p;
  p.melanin = look.f(P::skin_melanin);
  p.melaninBlend = look.f(P::skin_melanin_blend);
  p.haemoglobin = look.f(P::skin_haemoglobin);
  p.oxygenation = look.f(P::skin_oxygenation);
  return p;
}

SkinOptics skinOptics(const SkinPigments& p) {
  SkinOptics o;
  o.epidermisThicknessMm = p.epidermisThicknessMm;
  const double cm = clamp01(p.melanin), bm = clamp01(p.melaninBlend), ch = clamp01(p.haemoglobin);
  for (int c = 0; c < 3; ++c) {
    const double nm = kSkinWavelengthsNm[c], base = baselineAbsorption(nm);
    // Donner & Jensen 2006 eqs. 5-6: the pigment fraction replaces baseline tissue.
    o.epidermisAbsorption[c] =
        cm * (bm * eumelaninAbsorption(nm) + (1.0 - bm) * pheomelaninAbsorption(nm)) + (1.0 - cm) * base;
    o.dermisAbsorption[c] = ch * bloodAbsorption(c, clamp01(p.oxygenation)) + (1.0 - ch) * base;
    o.reducedScattering[c] = skinReducedScattering(nm);
  }
  return o;
}

glm::dvec3 skinAlbedo(const SkinPigments& p) {
  const SkinOptics o = skinOptics(p);
  glm::dvec3 r;
  for (int c = 0; c < 3; ++c) {
    // Epidermis: a finite KM layer of thickness d (Kubelka 1948):
    //   R1 = sinh(bSd) / (a sinh(bSd) + b cosh(bSd)),  T1 = b / (a sinh(bSd) + b cosh(bSd)).
    const KM e = kubelkaMunk(o.epidermisAbsorption[c], o.reducedScattering[c]);
    const double x = e.b * e.S * o.epidermisThicknessMm;
    const double den = e.a * std::sinh(x) + e.b * std::cosh(x);
    const double r1 = std::sinh(x) / den, t1 = e.b / den;
    // Dermis: semi-infinite, R_inf = a - b.
    const KM d = kubelkaMunk(o.dermisAbsorption[c], o.reducedScattering[c]);
    const double r2 = d.a - d.b;
    // The two layers with inter-reflections (Kubelka 1954): R = R1 + T1^2 R2 / (1 - R1 R2).
    r[c] = r1 + t1 * t1 * r2 / (1.0 - r1 * r2);
  }
  return r;
}

const std::vector<SkinRegion>& skinRegions() {
  // Located on the ICT-FaceKit M_Face layout from landmark vertices (docs/SKIN.md): nose tip
  // (0.50, 0.40), lips from the upper vermilion border (v 0.48) to the lower lip's fold (0.65) and
  // the mouth corners (0.31 / 0.69, 0.50), eye openings (0.34 / 0.66, 0.28), cheeks (0.34 / 0.66,
  // 0.46), ears (0.03-0.10 / 0.90-0.97, 0.30-0.50). The scales are artistic: lips carry
  // several times the blood of the cheek under a thin epidermis (Jimenez et al. 2010, Fig. 6
  // haemoglobin maps), the
  // lids' thin skin shows deoxygenated venous blood (bluish) and darker pigment.
  static const std::vector<SkinRegion> r = {
      {"lips", {0.50f, 0.565f}, {0.155f, 0.072f}, 0.45, 1.0, 5.0, -1.0, 0.4},
      {"nose", {0.50f, 0.42f}, {0.075f, 0.075f}, 0.3, 1.0, 1.5, -1.0, 1.0},
      {"cheek_right", {0.335f, 0.47f}, {0.08f, 0.075f}, 0.2, 1.0, 1.8, -1.0, 1.0},
      {"cheek_left", {0.665f, 0.47f}, {0.08f, 0.075f}, 0.2, 1.0, 1.8, -1.0, 1.0},
      {"eye_right", {0.342f, 0.285f}, {0.095f, 0.06f}, 0.4, 1.15, 2.0, 0.2, 1.0},
      {"eye_left", {0.658f, 0.285f}, {0.095f, 0.06f}, 0.4, 1.15, 2.0, 0.2, 1.0},
      {"ear_right", {0.065f, 0.40f}, {0.065f, 0.11f}, 0.5, 1.0, 2.2, -1.0, 1.0},
      {"ear_left", {0.935f, 0.40f}, {0.065f, 0.11f}, 0.5, 1.0, 2.2, -1.0, 1.0},
      {"brow_right", {0.335f, 0.215f}, {0.10f, 0.03f}, 0.0, 1.8, 1.0, -1.0, 1.0},
      {"brow_left", {0.665f, 0.215f}, {0.10f, 0.03f}, 0.0, 1.8, 1.0, -1.0, 1.0},
  };
  return r;
}

std::vector<SkinRegionSlot> skinRegionSlots() {
  const std::vector<SkinRegion>& r = skinRegions();
  auto mirrors = [](const SkinRegion& a, const SkinRegion& b) {
    return std::abs(a.centre.x + b.centre.x - 1.0f) < 1e-6f && a.centre.y == b.centre.y && a.radius == b.radius &&
           a.inner == b.inner && a.melaninScale == b.melaninScale && a.haemoglobinScale == b.haemoglobinScale &&
           a.oxygenation == b.oxygenation && a.epidermisScale == b.epidermisScale &&
           a.centre.x + a.radius.x <= 0.5f;  // a's ellipse (the left one) stays off the midline
  };
  std::vector<SkinRegionSlot> slots;
  std::vector<bool> taken(r.size(), false);
  for (size_t i = 0; i < r.size(); ++i) {
    if (taken[i]) continue;
    SkinRegionSlot s;
    s.region = int(i);
    for (size_t j = i + 1; j < r.size() && !s.mirrored; ++j) {
      if (taken[j]) continue;
      const bool ij = mirrors(r[i], r[j]), ji = mirrors(r[j], r[i]);
      if (ij || ji) {
        s.region = int(ij ? i : j);
        s.mirrored = true;
        taken[j] = true;
      }
    }
    slots.push_back(s);
  }
  return slots;
}

std::vector<glm::vec3> skinRegionTints(const SkinPigments& base) {
  const glm::dvec3 a0 = skinAlbedo(base);
  std::vector<glm::vec3> t;
  for (const SkinRegion& r : skinRegions()) {
    SkinPigments p = base;
    p.melanin = std::min(0.5, base.melanin * r.melaninScale);
    p.haemoglobin = std::min(0.2, base.haemoglobin * r.haemoglobinScale);
    if (r.oxygenation >= 0.0) p.oxygenation = r.oxygenation;
    p.epidermisThicknessMm = base.epidermisThicknessMm * r.epidermisScale;
    t.push_back(glm::vec3(skinAlbedo(p) / glm::max(a0, glm::dvec3(1e-6))));
  }
  return t;
}

}  // namespace eyetooth
