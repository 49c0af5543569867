// Shadow frusta (render/core/shadow_view.h) and the environment's dominant light
// (render/core/environment.h): what the shadow pass renders through and from.
#include <gtest/gtest.h>

#include <cmath>

#include "render/core/environment.h"
#include "render/core/shadow_view.h"

using namespace eyetooth;

namespace {

double angleDeg(const glm::dvec3& a, const glm::dvec3& b) {
  return std::acos(glm::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0)) * 180.0 / M_PI;
}

EnvironmentMap uniformMap(float radiance) {
  EnvironmentMap m;
  m.equirect = Image(128, 64, 4);
  for (size_t i = 0; i < m.equirect.pixels.size(); ++i) m.equirect.pixels[i] = (i % 4 == 3) ? 1.0f : radiance;
  return m;
}

}  // namespace

TEST(ShadowView, DirectionalMapCoversTheBoundingSphere) {
  const glm::vec3 c(10, -5, 3);
  const float r = 50;
  auto v = directionalShadowView(glm::vec3(1, 2, 0.5), c, r, 2.0f);
  ASSERT_TRUE(v);
  EXPECT_FALSE(v->perspective);
  const glm::vec3 mid = shadowMapCoord(*v, c);
  EXPECT_NEAR(mid.x, 0.5, 1e-5);
  EXPECT_NEAR(mid.y, 0.5, 1e-5);
  EXPECT_NEAR(mid.z, 2 * r, 1e-3);
  // Every point of the sphere maps inside the map and the depth range.
  const glm::vec3 l = glm::normalize(glm::vec3(1, 2, 0.5));
  for (const glm::vec3& d : {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1), -l, l,
                             glm::normalize(glm::cross(l, glm::vec3(0, 0, 1)))}) {
    const glm::vec3 q = shadowMapCoord(*v, c + 0.999f * r * glm::normalize(d));
    EXPECT_GE(q.x, 0.0f);
    EXPECT_LE(q.x, 1.0f);
    EXPECT_GE(q.y, 0.0f);
    EXPECT_LE(q.y, 1.0f);
    EXPECT_GT(q.z, v->nearPlane);
    EXPECT_LT(q.z, v->farPlane);
  }
  // Towards the light is nearer: the side facing it has the smaller depth.
  EXPECT_LT(shadowMapCoord(*v, c + r * 0.9f * l).z, shadowMapCoord(*v, c - r * 0.9f * l).z);
  EXPECT_NEAR(v->sourceSize, std::tan(glm::radians(1.0f)), 1e-6);
  EXPECT_NEAR(shadowTexelSize(*v, 1.0f, 1000), 2 * r / 1000, 1e-6);
}

TEST(ShadowView, PointLightFrustumIsTheTangentConeAndNoneFromInside) {
  const glm::vec3 c(0, 0, 0), lp(0, 0, 200);
  const float r = 60;
  auto v = pointShadowView(lp, c, r, 4.0f);
  ASSERT_TRUE(v);
  EXPECT_TRUE(v->perspective);
  EXPECT_NEAR(v->scale, r / std::sqrt(200.0f * 200.0f - r * r), 1e-5);
  // A point where the cone touches the sphere maps to the map's edge.
  const float s = r / 200.0f;  // sin of the half angle
  const glm::vec3 touch = c + r * glm::vec3(std::sqrt(1 - s * s), 0, s);
  EXPECT_NEAR(shadowMapCoord(*v, touch).x, 1.0f, 1e-3);
  EXPECT_NEAR(v->sourceSize, 200.0f * std::tan(glm::radians(2.0f)), 1e-3);
  EXPECT_FALSE(pointShadowView(glm::vec3(0, 0, 55), c, r, 2.0f));  // inside: no single frustum sees all
  EXPECT_FALSE(directionalShadowView(glm::vec3(0), c, r, 2.0f));
}

TEST(DominantLight, TheStudioKeyAndTheSkysSunNotTheMeanOfAllLights) {
  // The studio's key box is centred on (1, 0.9, 1.1) (render/core/environment.cpp); its rim and
  // fill lie on the other side, so the plain mean direction would point nearly straight up.
  const DominantLight studio = dominantLight(makeStudioEnvironment());
  EXPECT_LT(angleDeg(studio.direction, glm::dvec3(1.0, 0.9, 1.1)), 4.0);
  EXPECT_GT(studio.directionality, 0.3);
  const DominantLight sky = dominantLight(makeSkyEnvironment());
  EXPECT_LT(angleDeg(sky.direction, kSkySunDirection), 6.0);
}

TEST(DominantLight, ASpotLightIsFoundAndAUniformMapHasNoDirection) {
  EnvironmentMap m = uniformMap(0.01f);
  const glm::dvec3 target = glm::normalize(glm::dvec3(-0.3, 0.2, -0.9));
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 128; ++x)
      if (angleDeg(equirectDirection((x + 0.5) / 128, (y + 0.5) / 64), target) < 5.0)
        for (int c = 0; c < 3; ++c) m.equirect.at(x, y)[c] = 50.0f;
  const DominantLight d = dominantLight(m);
  EXPECT_LT(angleDeg(d.direction, target), 1.5);
  EXPECT_GT(d.directionality, 0.9);
  // Uniform: the share within 25 deg is the cone's solid angle over the sphere's, (1 - cos 25) / 2.
  EXPECT_NEAR(dominantLight(uniformMap(1.0f)).directionality, (1 - std::cos(25 * M_PI / 180)) / 2, 0.01);
}
