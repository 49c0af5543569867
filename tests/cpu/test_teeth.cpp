// The dentition: cylinder fit, the spec's diffuse-normal blends, generated geometry.
#include <gtest/gtest.h>

#include "render/core/noise.h"
#include "render/core/shading.h"
#include "render/core/teeth_model.h"

using namespace eyetooth;

TEST(Cylinder, FitRecoversAKnownCylinderFromNoisyPoints) {
  const glm::dvec3 axis = glm::normalize(glm::dvec3(0.08, 1.0, -0.05)), centre(1.5, -60.0, -12.0);
  const double radius = 24.0;
  const glm::dvec3 e1 = glm::normalize(glm::cross(axis, glm::dvec3(1, 0, 0))), e2 = glm::cross(axis, e1);
  std::vector<glm::dvec3> pts;
  uint32_t h = 1;
  auto rnd = [&]() { h = noise::hash(h + 0x9e3779b9u); return noise::rand01(h) * 2.0 - 1.0; };
  for (int i = 0; i < 2000; ++i) {
    // a 150° front arc, 12 mm tall, like the labial faces of a dental arch; ±0.1 mm noise
    const double a = glm::radians(15.0 + 150.0 * (i % 100) / 99.0), t = 12.0 * (i / 100) / 19.0 - 6.0;
    pts.push_back(centre + t * axis + (radius + 0.1 * rnd()) * (std::cos(a) * e1 + std::sin(a) * e2));
  }
  const Cylinder c = fitCylinder(pts, glm::dvec3(0, 1, 0));
  EXPECT_NEAR(c.radius, radius, 0.05);
  EXPECT_GT(std::abs(glm::dot(c.axis, axis)), std::cos(glm::radians(0.5)));
  // the fitted axis passes through the true axis: distance of `centre` from it
  const glm::dvec3 d = centre - c.point;
  EXPECT_LT(glm::length(d - glm::dot(d, c.axis) * c.axis), 0.1);
}

TEST(Cylinder, OutwardNormal) {
  Cylinder c{{0, 0, 0}, {0, 1, 0}, 10};
  EXPECT_NEAR(glm::length(c.normalAt({3, 7, 4}) - glm::dvec3(0.6, 0, 0.8)), 0.0, 1e-12);
}

TEST(DiffuseNormals, MatchHandComputedBlends) {
  // teeth (spec 1.2.4): n_d = normalize(0.9 n_c + 0.1 n_g); n_c = (0,0,1), n_g = (1,0,0)
  // -> (0.1, 0, 0.9) / sqrt(0.82) = (0.110432, 0, 0.993884)
  const glm::dvec3 t = shading::teethDiffuseNormal({0, 0, 1}, {1, 0, 0}, 0.9);
  EXPECT_NEAR(t.x, 0.110432, 1e-6);
  EXPECT_NEAR(t.y, 0.0, 1e-12);
  EXPECT_NEAR(t.z, 0.993884, 1e-6);
  // sclera: n_d = normalize(0.1 n_f + 0.9 n_g); n_f = (0,0,1), n_g = (0,1,0) -> (0, 0.993884, 0.110432)
  const glm::dvec3 s = shading::scleraDiffuseNormal({0, 0, 1}, {0, 1, 0}, 0.1);
  EXPECT_NEAR(s.y, 0.993884, 1e-6);
  EXPECT_NEAR(s.z, 0.110432, 1e-6);
}

TEST(Dentition, TwentyEightTeethInAnatomicalProportions) {
  const Dentition d = makeDentition(DentitionParams{});
  ASSERT_FALSE(d.teeth.positions.empty());
  ASSERT_FALSE(d.gums.positions.empty());
  glm::vec3 lo(1e9f), hi(-1e9f);
  for (auto& p : d.teeth.positions) { lo = glm::min(lo, p); hi = glm::max(hi, p); }
  // width: molars of a 52 mm inter-molar arch plus their own width; depth ≈ 28 mm + molar length
  EXPECT_GT(hi.x - lo.x, 50.0f);
  EXPECT_LT(hi.x - lo.x, 70.0f);
  EXPECT_GT(hi.z - lo.z, 28.0f);
  EXPECT_LT(hi.z - lo.z, 50.0f);
  // 28 distinct teeth: uv.x holds the tooth index / 28
  std::vector<bool> seen(28, false);
  for (auto& uv : d.teeth.uvs) seen[std::min(27, int(std::lround(uv.x * 28)))] = true;
  EXPECT_EQ(std::count(seen.begin(), seen.end(), true), 28);
  // the cylinders fitted to each arch's labial faces are near vertical (the crowns lean by a few
  // degrees) with an arch-sized radius
  for (const Cylinder& c : d.cylinders) {
    EXPECT_GT(std::abs(c.axis.y), std::cos(glm::radians(15.0))) << c.axis.x << " " << c.axis.y << " " << c.axis.z;
    EXPECT_GT(c.radius, 15.0);
    EXPECT_LT(c.radius, 40.0);
  }
}

// Crowns are closed shells: normals and triangle winding face out of each tooth (the shadow
// maps draw both sides, so an inside-out crown shadows itself; the shading's 10 % of n_g, spec
// 1.2.4, would also turn away from the viewer).
TEST(Dentition, CrownNormalsAndWindingFaceOutward) {
  const Dentition d = makeDentition(DentitionParams{});
  const MeshData& m = d.teeth;
  std::vector<glm::dvec3> centre(28, glm::dvec3(0.0));
  std::vector<int> count(28, 0);
  auto tooth = [&](size_t v) { return std::min(27, int(std::lround(m.uvs[v].x * 28))); };
  for (size_t v = 0; v < m.positions.size(); ++v) centre[size_t(tooth(v))] += glm::dvec3(m.positions[v]), ++count[size_t(tooth(v))];
  for (int t = 0; t < 28; ++t) centre[size_t(t)] /= std::max(count[size_t(t)], 1);
  size_t outward = 0, windingOut = 0, tris = m.indices.size() / 3;
  for (size_t v = 0; v < m.positions.size(); ++v)
    if (glm::dot(glm::dvec3(m.normals[v]), glm::dvec3(m.positions[v]) - centre[size_t(tooth(v))]) > 0) ++outward;
  for (size_t i = 0; i < m.indices.size(); i += 3) {
    const glm::dvec3 a(m.positions[m.indices[i]]), b(m.positions[m.indices[i + 1]]), c(m.positions[m.indices[i + 2]]);
    if (glm::dot(glm::cross(b - a, c - a), (a + b + c) / 3.0 - centre[size_t(tooth(m.indices[i]))]) > 0) ++windingOut;
  }
  EXPECT_GT(outward, m.positions.size() * 95 / 100);
  EXPECT_GT(windingOut, tris * 95 / 100);
}

TEST(Dentition, DeterministicPerSeed) {
  DentitionParams p;
  const Dentition a = makeDentition(p), b = makeDentition(p);
  EXPECT_EQ(a.teeth.positions, b.teeth.positions);
  p.seed = 99;
  EXPECT_NE(makeDentition(p).teeth.positions, a.teeth.positions);
}
