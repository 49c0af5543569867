// Skin colour without a scan: a two-layer (epidermis over dermis) Kubelka-Munk model driven by
// melanin and haemoglobin fractions, in the spirit of Donner & Jensen 2006 ("A Spectral BSSRDF
// for Shading Human Skin") and Jimenez et al. 2010 ("A Practical Appearance Model for Dynamic
// Facial Color"). The ONE place for the chromophore numbers: the baker derives its scattering
// coefficients from skinOptics(). Equations and sources: skin_color.cpp and docs/SKIN.md.
#pragma once
#include <glm/glm.hpp>
#include <vector>

namespace eyetooth {

class Look;

// Representative wavelengths of the sRGB primaries' dominant wavelengths, nm.
constexpr double kSkinWavelengthsNm[3] = {610.0, 550.0, 460.0};
constexpr double kEpidermisThicknessMm = 0.06;  // facial epidermis, about 0.05-0.1 mm (Sandby-Møller et al. 2003)

// Chromophore fractions (Donner & Jensen 2006, section 3); the look's defaults: skin.* in look_params.inc.
struct SkinPigments {
  double melanin = 0.0;        // C_m: melanosome volume fraction of the epidermis, 0..0.5
  double melaninBlend = 0.0;   // beta_m: eumelanin share of the melanin (rest pheomelanin), 0..1
  double haemoglobin = 0.0;   // C_h: blood volume fraction of the dermis, 0..0.2
  double oxygenation = 0.0;   // gamma: oxygenated share of the haemoglobin, 0..1
  double epidermisThicknessMm = kEpidermisThicknessMm;  // thinner on the lips' vermilion
};

// The look's skin.melanin, skin.melanin_blend, skin.haemoglobin, skin.oxygenation.
SkinPigments skinPigments(const Look& look);

// Per colour channel, evaluated at kSkinWavelengthsNm (R, G, B); millimetres.
struct SkinOptics {
  glm::dvec3 epidermisAbsorption;  // sigma_a of the epidermis, mm^-1
  glm::dvec3 dermisAbsorption;     // sigma_a of the dermis, mm^-1
  glm::dvec3 reducedScattering;    // sigma_s' of both layers, mm^-1 (Jacques 2013)
  double epidermisThicknessMm = 0.0;
};

SkinOptics skinOptics(const SkinPigments& p);

// Diffuse (body) reflectance of the two layers, linear RGB in (0, 1): the surface Fresnel
// reflection is the specular term's, not part of this albedo.
glm::dvec3 skinAlbedo(const SkinPigments& p);

// Procedural variation by face region, in the ICT-FaceKit UV layout (docs/SKIN.md): an ellipse
// in (u, 1 - v) (the layout picture's image coordinates, v down) and the pigment changes inside.
struct SkinRegion {
  const char* name;
  glm::vec2 centre, radius;   // image coordinates of the layout, [0,1]^2
  float inner;                // normalized radius where the edge's falloff starts (1 = hard edge)
  double melaninScale, haemoglobinScale, oxygenation;  // pigments inside = base × scale; oxygenation replaces (< 0: kept)
  double epidermisScale;  // epidermis thickness inside = base × scale
};
const std::vector<SkinRegion>& skinRegions();

// Albedo multiplier of each region at full strength: skinAlbedo(region pigments) / skinAlbedo(base).
std::vector<glm::vec3> skinRegionTints(const SkinPigments& base);

// The regions as skin.frag evaluates them (ET_SKIN_REGION_SLOTS of them): a left-right pair
// (the same radius, falloff and pigments, centres mirrored about u = 0.5, neither ellipse
// reaching the midline) is one slot, evaluated at u' = min(u, 1 - u); the others one slot each.
// Over a pair only one member's mask is ever non-zero, so the product over slots is the product
// over regions (tested). The ellipses' cost was 15 ms of the skin's 94 at 1280x720 on llvmpipe.
struct SkinRegionSlot {
  int region = 0;         // the skinRegions() entry (of a pair: the one with u < 0.5)
  bool mirrored = false;  // also stands for its mirror image
};
std::vector<SkinRegionSlot> skinRegionSlots();

}  // namespace eyetooth
