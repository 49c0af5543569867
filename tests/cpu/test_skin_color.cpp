// The skin colour model (render/core/skin_color.h): two-layer Kubelka-Munk from melanin and
// haemoglobin. Trends from the physics, reference points from measured skin, and the
// material constants skin.frag receives.
#include <gtest/gtest.h>

#include <algorithm>

#include "render/core/cpu_reference.h"
#include "render/core/material_constants.h"
#include "render/core/params.h"
#include "render/core/preset.h"
#include "render/core/shading.h"
#include "render/core/skin_color.h"
#include "shaders/common_constants.h"

using namespace eyetooth;

namespace {

SkinPigments pigments(double melanin, double haemoglobin = 0.03, double blend = 0.6) {
  SkinPigments p;
  p.oxygenation = 0.75;
  p.melanin = melanin;
  p.haemoglobin = haemoglobin;
  p.melaninBlend = blend;
  return p;
}

glm::dvec3 srgb8(const glm::dvec3& c) {
  return {255.0 * shading::srgbEncode(c.r), 255.0 * shading::srgbEncode(c.g), 255.0 * shading::srgbEncode(c.b)};
}

}  // namespace

TEST(SkinColor, ValuesAreInsideTheUnitIntervalOverTheWholeRange) {
  for (double m : {0.0, 0.01, 0.1, 0.3, 0.5})
    for (double h : {0.0, 0.02, 0.1, 0.2})
      for (double b : {0.0, 0.5, 1.0}) {
        const glm::dvec3 a = skinAlbedo(pigments(m, h, b));
        for (int c = 0; c < 3; ++c) {
          EXPECT_GT(a[c], 0.0) << m << " " << h << " " << b;
          EXPECT_LT(a[c], 1.0) << m << " " << h << " " << b;
        }
      }
}

TEST(SkinColor, MoreMelaninIsDarkerInEveryChannel) {
  glm::dvec3 prev = skinAlbedo(pigments(0.0));
  for (double m = 0.02; m <= 0.5; m += 0.02) {
    const glm::dvec3 a = skinAlbedo(pigments(m));
    for (int c = 0; c < 3; ++c) EXPECT_LT(a[c], prev[c]) << m << " channel " << c;
    prev = a;
  }
}

TEST(SkinColor, HaemoglobinRaisesRedRelativeToGreen) {
  double prev = 0.0;
  // Over Donner & Jensen 2006's range 0-0.1: beyond, blood darkens the red as well and r/g saturates.
  for (double h : {0.0, 0.01, 0.02, 0.05, 0.1}) {
    const glm::dvec3 a = skinAlbedo(pigments(0.03, h));
    EXPECT_GT(a.r / a.g, prev) << h;
    prev = a.r / a.g;
  }
  // Deoxygenated blood absorbs more red (Prahl 1999: 9443 vs 1506 at 610 nm): bluer.
  SkinPigments oxy = pigments(0.03, 0.05), venous = oxy;
  venous.oxygenation = 0.2;
  const glm::dvec3 a = skinAlbedo(oxy), b = skinAlbedo(venous);
  EXPECT_LT(b.r / b.b, a.r / a.b);
}

TEST(SkinColor, PheomelaninIsRedderThanEumelanin) {
  const glm::dvec3 eu = skinAlbedo(pigments(0.15, 0.02, 1.0)), pheo = skinAlbedo(pigments(0.15, 0.02, 0.0));
  EXPECT_GT(pheo.r / pheo.b, 0.0);
  EXPECT_GT(pheo.r, eu.r);  // pheomelanin absorbs less at long wavelengths (lambda^-4.75 vs ^-3.33)
}

TEST(SkinColor, ThreeTonesLandOnMeasuredSkin) {
  // Reference points: the X-Rite ColorChecker's "light skin" patch is sRGB (194, 150, 130) and
  // its "dark skin" (115, 82, 68) (X-Rite 2005 / BabelColor averages); the model's light tone
  // (melanin 0.05, Jacques 1998's 1.3-6.3% for light skin) must be within 12 of the light patch
  // in every channel (it is fitted to it), the medium tone (0.15, within 11-16%) between the two,
  // the dark tone (0.4, within 18-43%) darker than the dark patch.
  const glm::dvec3 light = srgb8(skinAlbedo(pigments(0.05))), medium = srgb8(skinAlbedo(pigments(0.15))),
                   dark = srgb8(skinAlbedo(pigments(0.4)));
  const glm::dvec3 patchLight(194, 150, 130), patchDark(115, 82, 68);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(light[c], patchLight[c], 12.0) << c;
    EXPECT_LT(medium[c], patchLight[c]) << c;
    EXPECT_GT(medium[c], patchDark[c] - 25.0) << c;
    EXPECT_LT(dark[c], patchDark[c]) << c;
  }
  for (const glm::dvec3& t : {light, medium, dark}) {  // skin hue: R > G > B
    EXPECT_GT(t.r, t.g);
    EXPECT_GT(t.g, t.b);
  }
}

TEST(SkinColor, OpticsAreTheOnePlaceForTheNumbers) {
  const SkinOptics o = skinOptics(pigments(0.1, 0.05));
  for (int c = 0; c < 3; ++c) {
    EXPECT_GT(o.epidermisAbsorption[c], 0.0);
    EXPECT_GT(o.dermisAbsorption[c], 0.0);
    EXPECT_GT(o.reducedScattering[c], 0.0);
  }
  // Melanin absorbs most in the blue, blood least in the red; scattering falls with wavelength.
  EXPECT_GT(o.epidermisAbsorption.b, o.epidermisAbsorption.r);
  EXPECT_GT(o.dermisAbsorption.g, o.dermisAbsorption.r);
  EXPECT_GT(o.reducedScattering.b, o.reducedScattering.r);
  // Jacques 2013's skin: 4.6 mm^-1 at 500 nm, (550/500)^-1.421 at green.
  EXPECT_NEAR(o.reducedScattering.g, 4.6 * std::pow(1.1, -1.421), 1e-9);
  EXPECT_DOUBLE_EQ(o.epidermisThicknessMm, kEpidermisThicknessMm);
}

TEST(SkinColor, RegionsMatchTheShaderAndTintAsDesigned) {
  ASSERT_EQ(skinRegions().size(), size_t(ET_SKIN_REGIONS));
  const auto tints = skinRegionTints(pigments(0.03));
  auto tint = [&](const char* name) {
    for (size_t i = 0; i < skinRegions().size(); ++i)
      if (std::string(skinRegions()[i].name) == name) return tints[i];
    ADD_FAILURE() << name;
    return glm::vec3(1.0f);
  };
  const glm::vec3 lips = tint("lips"), cheek = tint("cheek_left"), eye = tint("eye_right"), brow = tint("brow_left");
  EXPECT_GT(lips.r / lips.g, 1.05f);  // redder
  EXPECT_GT(cheek.r / cheek.g, 1.0f);
  EXPECT_LT(eye.g, 1.0f);             // darker
  EXPECT_GT(eye.b / eye.r, 1.0f);     // and bluish relative to red
  EXPECT_LT(brow.r, 0.9f);            // hair-toned: much darker
}

// skin.frag's folded slots (skinRegionSlots) against the CPU reference's product over every
// region (skinRegionTint): the same tint wherever on the layout, at full strength, in double
// precision as the shader's formula. A slot that folded two regions whose ellipses reached the
// midline, or whose tints differed, fails it.
TEST(SkinColor, TheShadersFoldedRegionSlotsGiveEveryRegionsTint) {
  const std::vector<SkinRegionSlot> slots = skinRegionSlots();
  ASSERT_EQ(slots.size(), size_t(ET_SKIN_REGION_SLOTS));
  size_t covered = 0;
  for (const SkinRegionSlot& sl : slots) covered += sl.mirrored ? 2 : 1;
  EXPECT_EQ(covered, skinRegions().size());
  Look look;
  MaterialConstants c = materialConstants(look, "skin");
  c.regionStrength = 1.0f;
  ASSERT_EQ(c.regionTints.size(), skinRegions().size());
  double worst = 0.0;
  for (int y = 0; y <= 200; ++y)
    for (int x = 0; x <= 200; ++x) {
      const glm::dvec2 uv(x / 200.0, y / 200.0);
      const glm::dvec2 p(uv.x, 1.0 - uv.y), folded(std::min(p.x, 1.0 - p.x), p.y);
      glm::dvec3 t(1.0);
      for (const SkinRegionSlot& sl : slots) {
        const double m = skinRegionMask(skinRegions()[size_t(sl.region)], sl.mirrored ? folded : p);
        t *= glm::max(glm::dvec3(0.0), glm::mix(glm::dvec3(1.0), glm::dvec3(c.regionTints[size_t(sl.region)]), m));
      }
      const glm::dvec3 want = skinRegionTint(c, uv);
      worst = std::max(worst, glm::length(t - want));
    }
  EXPECT_LT(worst, 1e-6);
}

TEST(SkinColor, MaterialConstantsFollowTheLook) {
  Look look;
  MaterialConstants c = materialConstants(look, "skin");
  EXPECT_TRUE(c.albedoFromModel);
  const glm::vec3 model(skinAlbedo(skinPigments(look)));
  EXPECT_EQ(c.albedo, model);
  EXPECT_EQ(c.specularExponent, 40.0f);   // spec 1.3.1: a blend of 40 and 100 for skin
  EXPECT_EQ(c.specularExponent2, 100.0f);
  EXPECT_EQ(c.regionTints.size(), skinRegions().size());
  ASSERT_EQ(applyOverride("skin.albedo_mode=constant", look), "");
  c = materialConstants(look, "skin");
  EXPECT_FALSE(c.albedoFromModel);
  EXPECT_EQ(c.albedo, look.v3(P::skin_diffuse_albedo));
  EXPECT_TRUE(c.regionTints.empty());
  // A group without a second lobe: both exponents equal, mix 0 (surface.frag's one lobe).
  const MaterialConstants s = materialConstants(look, "surface");
  EXPECT_EQ(s.specularExponent2, s.specularExponent);
  EXPECT_EQ(s.specularMix, 0.0f);
}
