// The eye on the CPU: corneal geometry, refraction, caustic normal, pupil model, textures.
#include <gtest/gtest.h>

#include <cmath>

#include "render/core/eye_model.h"
#include "render/core/eye_textures.h"
#include "render/core/params.h"
#include "render/core/pupil.h"

using namespace eyetooth;

TEST(EyeGeometry, DefaultsMatchNishinoNayar) {
  const EyeGeometry g;
  // REFERENCES.md: solving the ellipsoid at r = 5.5 gives ≈ 2.16 mm from limbus plane to apex.
  EXPECT_NEAR(g.capHeight(), 2.16, 0.01);
  EXPECT_NEAR(g.limbusZ(), std::sqrt(144.0 - 30.25), 1e-12);
  EXPECT_NEAR(g.apexZ() - g.irisZ(), 3.0, 1e-12);  // anterior chamber depth
  EXPECT_LT(g.irisZ(), g.limbusZ());
  // the apex normal is the optical axis; the ellipsoid equation holds on the limbus circle
  EXPECT_NEAR(glm::length(g.corneaNormal({0, 0, g.apexZ()}) - glm::dvec3(0, 0, 1)), 0.0, 1e-12);
  const double za = g.capHeight();
  EXPECT_NEAR(g.p() * za * za - 2 * g.corneaApexRadius * za + 5.5 * 5.5, 0.0, 1e-9);
}

TEST(EyeGeometry, AxialRayPassesStraightToTheIrisCentre) {
  const EyeGeometry g;
  auto hit = traceToIris(g, 1.336, {0, 0, 100}, {0, 0, -1});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->corneaPoint.z, g.apexZ(), 1e-9);
  EXPECT_NEAR(glm::length(glm::dvec2(hit->irisPoint)), 0.0, 1e-9);
  EXPECT_NEAR(hit->irisPoint.z, g.irisZ(), 1e-9);
}

TEST(EyeGeometry, RefractionBendsTowardsTheNormalBySnellsLaw) {
  const EyeGeometry g;
  const glm::dvec3 d = glm::normalize(glm::dvec3(0.3, 0.0, -1.0));
  auto hit = intersectCornea(g, glm::dvec3(-3, 0, 30), d);
  ASSERT_TRUE(hit);
  auto t = refractRay(d, hit->normal, 1.0 / 1.336);
  ASSERT_TRUE(t);
  const double sinI = glm::length(glm::cross(-d, hit->normal)), sinT = glm::length(glm::cross(-*t, hit->normal));
  EXPECT_NEAR(sinI, 1.336 * sinT, 1e-9);
  // refraction magnifies: the iris point seen is closer to the axis than the straight ray would reach
  auto iris = traceToIris(g, 1.336, glm::dvec3(-3, 0, 30), d);
  ASSERT_TRUE(iris);
  const glm::dvec3 straight = hit->point + d * ((g.irisZ() - hit->point.z) / d.z);
  EXPECT_LT(std::abs(iris->irisPoint.x), std::abs(straight.x) + 1e-9);
}

TEST(EyeGeometry, ConcaveNormalInvertsXYAndScalesZ) {
  const EyeGeometry g;
  // By hand at (x, y) = (3, 0): z_a = (7.8 - sqrt(7.8² - 0.75·9)) / 0.75 = 0.59388;
  // n_c ∝ (3, 0, 7.8 - 0.75·0.59388) = (3, 0, 7.35459); concave ∝ (-3, 0, 7.35459·0.3).
  const glm::dvec3 expected = glm::normalize(glm::dvec3(-3.0, 0.0, 7.354590 * 0.3));
  const glm::dvec3 n = concaveIrisNormal(g, 3.0, 0.0, 0.3);
  EXPECT_NEAR(glm::length(n - expected), 0.0, 1e-5);
  EXPECT_NEAR(glm::length(concaveIrisNormal(g, 0, 0, 0.3) - glm::dvec3(0, 0, 1)), 0.0, 1e-12);
}

TEST(EyeGeometry, EyeballMeshIsClosedAndOutwardFacing) {
  const EyeGeometry g;
  const MeshData m = makeEyeballMesh(g, 32, 16, 8);
  ASSERT_EQ(m.positions.size(), m.normals.size());
  double signedVolume = 0;
  for (size_t i = 0; i < m.indices.size(); i += 3) {
    const glm::dvec3 a = m.positions[m.indices[i]], b = m.positions[m.indices[i + 1]], c = m.positions[m.indices[i + 2]];
    signedVolume += glm::dot(a, glm::cross(b, c)) / 6.0;
  }
  // counter-clockwise outside faces give a positive volume close to the sphere's (4/3)π 12³ ≈ 7238 mm³
  EXPECT_GT(signedVolume, 6500);
  EXPECT_LT(signedVolume, 7600);
}

TEST(Pupil, MatchesWatsonYellottAndStaysInRange) {
  // Stanley & Davies at F = L·a, age 28.58 removes the age term.
  const double L = 100, a = 2827;
  const double q = std::pow(L * a / 846.0, 0.41);
  EXPECT_NEAR(pupilDiameterMm(L, a, 28.58), 7.75 - 5.75 * q / (q + 2), 1e-12);
  EXPECT_NEAR(pupilDiameterMm(1e4, a, 28.58), 2.16, 0.05);   // bright daylight ≈ 2 mm
  EXPECT_NEAR(pupilDiameterMm(1e-3, a, 28.58), 7.49, 0.05);  // dark ≈ 7.5 mm
  double prev = 100;
  for (double logL = -4; logL <= 5; logL += 0.25) {
    const double d = pupilDiameterMm(std::pow(10, logL), a, 30);
    EXPECT_LT(d, prev) << "monotone decreasing in luminance";
    EXPECT_GE(d, 2.0);
    EXPECT_LE(d, 8.0);
    prev = d;
  }
  EXPECT_LT(pupilDiameterMm(100, a, 70), pupilDiameterMm(100, a, 25)) << "older eyes have smaller pupils";
}

TEST(Pupil, ConvergesWithAsymmetricTimeConstants) {
  PupilState p;
  p.settle(6.0);
  // constriction, τ = 0.3 s: after one τ, 63.2% of the way
  for (int i = 0; i < 30; ++i) p.advance(2.0, 0.01, 0.3, 1.5);
  EXPECT_NEAR(p.diameter(), 6.0 - 4.0 * (1 - std::exp(-1.0)), 1e-9);
  p.settle(2.0);
  for (int i = 0; i < 150; ++i) p.advance(6.0, 0.01, 0.3, 1.5);
  EXPECT_NEAR(p.diameter(), 2.0 + 4.0 * (1 - std::exp(-1.0)), 1e-9);
  // frame-rate independent: one big step equals many small ones
  PupilState a, b;
  a.settle(6); b.settle(6);
  a.advance(3, 1.0, 0.3, 1.5);
  for (int i = 0; i < 100; ++i) b.advance(3, 0.01, 0.3, 1.5);
  EXPECT_NEAR(a.diameter(), b.diameter(), 1e-9);
}

TEST(Pupil, ManualModeAndLookScale) {
  Look l;
  l.setI(P::pupil_mode, 1);
  l.setF(P::pupil_diameter, 5.5f);
  EXPECT_FLOAT_EQ(float(pupilTargetMm(l, 1000.0)), 5.5f);
  l.setI(P::pupil_mode, 0);
  EXPECT_GT(pupilTargetMm(l, 0.001), pupilTargetMm(l, 10.0));
}

TEST(EyeTextures, DeterministicPerSeedAndDifferentAcrossSeeds) {
  IrisTextureParams a{IrisColor::Blue, 3, 128};
  const Image i1 = generateIrisTexture(a), i2 = generateIrisTexture(a);
  EXPECT_EQ(i1.pixels, i2.pixels);
  a.seed = 4;
  EXPECT_NE(generateIrisTexture(a).pixels, i1.pixels);
  ScleraTextureParams s{7, 0.5f, 128};
  const Image s1 = generateScleraTexture(s), s2 = generateScleraTexture(s);
  EXPECT_EQ(s1.pixels, s2.pixels);
  s.seed = 8;
  EXPECT_NE(generateScleraTexture(s).pixels, s1.pixels);
}

TEST(EyeTextures, IrisColoursDifferAndVascularityAddsRed) {
  auto mean = [](const Image& img, int c) {
    double s = 0;
    for (size_t i = c; i < img.pixels.size(); i += 4) s += img.pixels[i];
    return s / (img.pixels.size() / 4);
  };
  const Image brown = generateIrisTexture({IrisColor::Brown, 1, 128});
  const Image blue = generateIrisTexture({IrisColor::Blue, 1, 128});
  EXPECT_GT(mean(brown, 0), mean(brown, 2));  // brown: red over blue
  EXPECT_GT(mean(blue, 2), mean(blue, 0));    // blue: blue over red
  const Image clean = generateScleraTexture({7, 0.0f, 256}), veiny = generateScleraTexture({7, 1.0f, 256});
  EXPECT_GT(mean(veiny, 0) - mean(veiny, 1), mean(clean, 0) - mean(clean, 1));
  // the bump height carries the vessel relief extracted from the colour
  EXPECT_GT(mean(veiny, 3), mean(clean, 3));
}
