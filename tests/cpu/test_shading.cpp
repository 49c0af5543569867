// The spec's formulas against hand-computed values (Chiang & Fyffe 2010, 1.2.1 and 1.3.1).
#include <gtest/gtest.h>

#include "render/core/shading.h"

using namespace eyetooth::shading;

TEST(Shading, SoftTerminatorAtKeyAngles) {
  EXPECT_DOUBLE_EQ(softTerminator(1.0), 1.0);
  // θ = π/2: exp(-(π/2)²/2 - (π/2)⁶/10) = exp(-1.2337 - 1.5022) = 0.06484
  EXPECT_NEAR(softTerminator(0.0), std::exp(-std::pow(kPi / 2, 2) / 2 - std::pow(kPi / 2, 6) / 10), 1e-12);
  EXPECT_NEAR(softTerminator(0.0), 0.0648375, 1e-6);
  // θ = π: exp(-π²/2 - π⁶/10) ≈ 1.9e-44, zero for any display
  EXPECT_LT(softTerminator(-1.0), 1e-40);
  EXPECT_GT(softTerminator(-1.0), 0.0);
}

TEST(Shading, SoftTerminatorIsNearLambertWhenLitAndSmoothWhenNot) {
  for (double t = 0; t < 1.2; t += 0.1) EXPECT_NEAR(softTerminator(std::cos(t)), std::cos(t), 0.06) << t;
  double prev = 2;
  for (double t = 0; t <= kPi; t += 0.01) {
    const double v = softTerminator(std::cos(t));
    EXPECT_LT(v, prev);
    prev = v;
  }
}

TEST(Shading, BlinnPhongNormalization) {
  // (k+2)(k+4)/(8π(2^(-k/2)+k))
  EXPECT_NEAR(blinnPhongNormalization(1), 3.0 * 5.0 / (8 * kPi * (std::pow(2, -0.5) + 1)), 1e-12);
  EXPECT_NEAR(blinnPhongNormalization(1), 0.3496155, 1e-6);
  EXPECT_NEAR(blinnPhongNormalization(50), 52.0 * 54.0 / (8 * kPi * (std::pow(2, -25) + 50)), 1e-12);
  EXPECT_NEAR(blinnPhongNormalization(50), 2.2345354, 1e-6);
  EXPECT_NEAR(blinnPhongNormalization(800), 802.0 * 804.0 / (8 * kPi * 800), 1e-9);
  EXPECT_NEAR(blinnPhongNormalization(800), 32.070119, 1e-5);
}

TEST(Shading, FresnelAtNormalAndGrazingIncidence) {
  EXPECT_NEAR(fresnel(1.4, 1.0), (0.4 * 0.4) / (2.4 * 2.4), 1e-15);  // 0.02778
  EXPECT_NEAR(fresnel(1.33, 1.0), 0.020059, 1e-6);
  EXPECT_NEAR(fresnel(1.4, 0.0), 1.0, 1e-15);  // ((i-1)² + 4i)/(i+1)² = 1
  EXPECT_NEAR(fresnel(1.4, -0.5), 1.0, 1e-15);  // max(0, n·v) clamps back-facing views to grazing
  EXPECT_GT(fresnel(1.4, 0.2), fresnel(1.4, 0.8));
}

TEST(Shading, SpecularIsZeroBelowTheGeometricHorizon) {
  const glm::dvec3 n(0, 0, 1), v(0, 0, 1);
  EXPECT_EQ(specular(n, n, glm::normalize(glm::dvec3(1, 0, -0.01)), v, 50, 1.4), 0.0);
  // mirror configuration: n·h = 1 so S = norm(k) · F(n·v)
  const glm::dvec3 l = glm::normalize(glm::dvec3(1, 0, 1)), v2 = glm::normalize(glm::dvec3(-1, 0, 1));
  EXPECT_NEAR(specular(n, n, l, v2, 50, 1.4), blinnPhongNormalization(50) * fresnel(1.4, std::sqrt(0.5)), 1e-12);
}

TEST(Shading, PhysicalLightSpecularIsTheLobeAsABrdf) {
  // shading.light_specular = physical: S x pi (n.l). In the mirror configuration at 45 degrees,
  // pi cos 45 = 2.22 times the spec's; a normalized BRDF integrates to at most 1 over the
  // hemisphere with the cosine: the physical S / (pi E) is that BRDF.
  const glm::dvec3 n(0, 0, 1), l = glm::normalize(glm::dvec3(1, 0, 1)), v = glm::normalize(glm::dvec3(-1, 0, 1));
  EXPECT_NEAR(specular(n, n, l, v, 50, 1.4, true), specular(n, n, l, v, 50, 1.4) * kPi * std::sqrt(0.5), 1e-12);
  EXPECT_EQ(specular(n, n, glm::normalize(glm::dvec3(1, 0, -0.01)), v, 50, 1.4, true), 0.0);
  // Albedo of the physical lobe (F = 1 via ior -> large is not available; use the lobe alone):
  // integral of N(k) (n.h)^k cos over the hemisphere for v = n is close to 1 (the normalization's point).
  double sum = 0.0;
  const int N = 400;
  for (int j = 0; j < N; ++j)
    for (int i = 0; i < N; ++i) {
      const double th = (j + 0.5) / N * kPi / 2, ph = (i + 0.5) / N * 2 * kPi;
      const glm::dvec3 w(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
      const glm::dvec3 h = glm::normalize(w + n);
      sum += blinnPhongNormalization(50) * std::pow(glm::dot(n, h), 50) * std::cos(th) * std::sin(th) * (kPi / 2 / N) *
             (2 * kPi / N);
    }
  EXPECT_NEAR(sum, 1.0, 0.05);
}

TEST(Shading, DisplayTransforms) {
  EXPECT_DOUBLE_EQ(srgbEncode(0.0), 0.0);
  EXPECT_NEAR(srgbEncode(1.0), 1.0, 1e-12);
  EXPECT_NEAR(srgbEncode(0.18), 0.46135, 1e-4);
  EXPECT_NEAR(filmic(0.0), 0.0, 1e-12);
  EXPECT_NEAR(filmic(100.0), 1.0, 0.01);
  EXPECT_GT(filmic(0.5), filmic(0.4));
}
