// The small parts' derived geometry (render/core/part_geometry.h): the eye-occlusion rim and
// its mask, lash strand coordinates, and the tongue island of the ICT head's M_GumsTongue.
#include <gtest/gtest.h>

#include <cmath>

#include "render/core/params.h"
#include "render/core/part_geometry.h"
#include "render/core/scene_parts.h"

namespace eyetooth {
namespace {

// A flat disc of radius r in the z = 0 plane, rings of quads around a centre vertex; with
// `seam`, the vertices of the u = 0 column are duplicated (a UV seam, not a rim).
MeshData disc(float r, int rings, int segments, bool seam) {
  MeshData m;
  m.positions.push_back(glm::vec3(0.0f));
  m.uvs.push_back(glm::vec2(0.5f));
  const int cols = seam ? segments + 1 : segments;
  for (int i = 1; i <= rings; ++i)
    for (int j = 0; j < cols; ++j) {
      const float a = 2.0f * 3.14159265f * float(j) / float(segments), rr = r * float(i) / float(rings);
      m.positions.push_back({rr * std::cos(a), rr * std::sin(a), 0.0f});
      m.uvs.push_back({float(j) / float(segments), float(i) / float(rings)});
    }
  auto at = [&](int ring, int j) { return uint32_t(ring == 0 ? 0 : 1 + (ring - 1) * cols + (seam ? j : j % segments)); };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const uint32_t a = at(i, j), b = at(i, j + 1), c = at(i + 1, j + 1), d = at(i + 1, j);
      if (i == 0) {
        m.indices.insert(m.indices.end(), {a, d, c});
      } else {
        m.indices.insert(m.indices.end(), {a, d, c, a, c, b});
      }
    }
  m.normals.assign(m.positions.size(), glm::vec3(0, 0, 1));
  return m;
}

TEST(OcclusionRim, ADiscHasOneLoopAtItsEdgeAndItsDepthIsTheRadius) {
  for (bool seam : {false, true}) {
    const OcclusionRim rim = occlusionRim(disc(5.0f, 4, 32, seam));
    ASSERT_EQ(rim.loops.size(), 1u) << "seam " << seam;
    EXPECT_EQ(rim.points.size(), 33u);  // 32 rim vertices, closed
    EXPECT_EQ(rim.points.front(), rim.points.back());
    EXPECT_NEAR(glm::length(glm::vec3(rim.loops[0])), 0.0f, 1e-4f);
    EXPECT_NEAR(rim.loops[0].w, 5.0f * std::cos(3.14159265f / 32.0f), 1e-3f);  // the centre to the chords
    EXPECT_NEAR(rim.loopExtent[0].y, 5.0f, 0.05f);
    EXPECT_NEAR(rimDistance(rim, glm::vec3(4.0f, 0.0f, 0.0f)), 1.0f, 0.01f);
    EXPECT_NEAR(rimDistance(rim, glm::vec3(0.0f, 5.0f, 0.0f)), 0.0f, 1e-4f);
  }
}

TEST(OcclusionRim, TheMaskIsOneOnTheRimZeroInsideAndLighterAlongTheLowerLid) {
  const OcclusionRim rim = occlusionRim(disc(5.0f, 4, 64, false));
  EXPECT_NEAR(occlusionMask(rim, {0.0f, 5.0f, 0.0f}, 0.6f, 0.5f), 1.0f, 1e-3f);
  EXPECT_NEAR(occlusionMask(rim, {0.0f, 0.0f, 0.0f}, 0.6f, 0.5f), 0.0f, 1e-6f);
  EXPECT_NEAR(occlusionMask(rim, {0.0f, 0.0f, 0.0f}, 1.0f, 0.5f), 0.0f, 1e-3f);  // the centre is the deepest point
  // Softer reaches further in; the lower lid gets lower_lid of the upper's darkening.
  const float up = occlusionMask(rim, {0.0f, 3.5f, 0.0f}, 0.6f, 0.5f);
  const float down = occlusionMask(rim, {0.0f, -3.5f, 0.0f}, 0.6f, 0.5f);
  EXPECT_GT(up, 0.05f);
  EXPECT_NEAR(down, 0.5f * up, 1e-3f);
  EXPECT_GT(occlusionMask(rim, {0.0f, 3.5f, 0.0f}, 0.9f, 0.5f), up);
  EXPECT_LT(occlusionMask(rim, {0.0f, 3.5f, 0.0f}, 0.3f, 0.5f), up);
  // No rim (a closed shell): no darkening.
  EXPECT_EQ(occlusionMask(OcclusionRim{}, {0.0f, 0.0f, 0.0f}, 0.6f, 0.5f), 0.0f);
}

// A lash card: `width` mm along x (the lid), `length` mm towards +z (the front), as a grid;
// UVs rect [u0, u0 + du] x [v0, v0 + dv] with v along the strand, flipped when `tipAtLowV`.
void addCard(MeshData& m, float width, float length, glm::vec2 uv0, glm::vec2 duv, bool tipAtLowV, float y) {
  const uint32_t base = uint32_t(m.positions.size());
  const int nx = 8, ny = 3;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const float s = float(i) / nx, t = float(j) / ny;
      m.positions.push_back({width * s, y, length * t});
      m.uvs.push_back({uv0.x + duv.x * s, uv0.y + duv.y * (tipAtLowV ? 1.0f - t : t)});
    }
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const uint32_t a = base + uint32_t(j * (nx + 1) + i), b = a + 1, c = a + uint32_t(nx + 1) + 1, d = a + uint32_t(nx + 1);
      m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
    }
}

TEST(LashStrands, CoordinatesRunAlongTheLidInMmAndFromRootToTipPerCard) {
  MeshData m;
  addCard(m, 30.0f, 9.0f, {0.0f, 0.0f}, {0.5f, 0.15f}, false, 0.0f);
  addCard(m, 24.0f, 6.0f, {0.5f, 0.5f}, {0.4f, 0.12f}, true, -8.0f);  // the root at high v
  const std::vector<glm::vec4> c = lashStrandCoordinates(m, glm::vec3(0, 0, 1));
  ASSERT_EQ(c.size(), m.positions.size());
  for (size_t i = 0; i < c.size(); ++i) {
    const glm::vec3 p = m.positions[i];
    const bool second = i >= 36;
    EXPECT_NEAR(c[i].x, p.x, 1e-3f) << i;                            // mm along the lid from the card's end
    EXPECT_NEAR(c[i].y, p.z / (second ? 6.0f : 9.0f), 1e-4f) << i;    // root (back) 0 .. tip (front) 1
    EXPECT_NEAR(c[i].z, p.x / (second ? 24.0f : 30.0f), 1e-4f) << i;
    EXPECT_EQ(c[i].w, second ? 2.0f : 1.0f) << i;  // both point out: upper-lid cards
  }
  // Seen from the other side (front = -z), the roots are at the other end.
  const std::vector<glm::vec4> back = lashStrandCoordinates(m, glm::vec3(0, 0, -1));
  EXPECT_NEAR(back[0].y, 1.0f, 1e-4f);
  // A card whose strands hang down (-y) is a lower lid's: negative card numbers.
  MeshData lower;
  addCard(lower, 24.0f, 6.0f, {0.0f, 0.0f}, {0.4f, 0.12f}, false, 0.0f);
  for (glm::vec3& p : lower.positions) p = glm::vec3(p.x, -p.z, 0.3f * p.z);  // down and a little out
  const std::vector<glm::vec4> l = lashStrandCoordinates(lower, glm::vec3(0, 0, 1));
  EXPECT_EQ(l[0].w, -1.0f);
  EXPECT_NEAR(l.back().y, 1.0f, 1e-4f);
}

TEST(TongueMask, TheIctHeadsTongueIsTheIslandInsideTheLowerArch) {
  Look look;  // the default head
  SceneBuilder b;
  const SceneParts& s = b.build(look);
  const ScenePart* gums = nullptr;
  std::vector<const MeshData*> teeth;
  for (const ScenePart& p : s.parts) {
    if (p.name == "M_GumsTongue") gums = &p;
    if (p.model == ShadingModel::Teeth) teeth.push_back(p.mesh.get());
  }
  ASSERT_NE(gums, nullptr);
  ASSERT_EQ(gums->dentition, 0);
  const SceneDentition& den = s.dentitions[0];
  const std::vector<glm::vec4> mask = tongueMask(*gums->mesh, den, teeth);
  ASSERT_EQ(mask.size(), gums->mesh->positions.size());
  size_t n = 0;
  glm::dvec3 c(0.0);
  float maxY = -1e30f;
  for (size_t i = 0; i < mask.size(); ++i)
    if (mask[i].x > 0.5f) ++n, c += glm::dvec3(gums->mesh->positions[i]), maxY = std::max(maxY, gums->mesh->positions[i].y);
  // The FaceKit's tongue island: 481 of 3362 vertices, centred, below the bite, under the upper teeth.
  EXPECT_EQ(n, 481u);
  c /= double(std::max<size_t>(n, 1));
  EXPECT_NEAR(c.x, 0.0, 1.0);
  EXPECT_LT(c.y, den.archY.y);
  EXPECT_LT(maxY, den.archY.z);
  // Without teeth there is no arch to be inside: nothing is tongue.
  const std::vector<glm::vec4> none = tongueMask(*gums->mesh, den, {});
  for (const glm::vec4& v : none) ASSERT_EQ(v.x, 0.0f);
}

}  // namespace
}  // namespace eyetooth
