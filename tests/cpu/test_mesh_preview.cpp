// A big mesh's preview triangles (render/core/mesh_preview.h): vertex clustering over the same
// vertices, about the asked-for count, the same surface (area, orientation), nothing invalid.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <tuple>

#include <glm/geometric.hpp>

#include "render/core/mesh_data.h"
#include "render/core/mesh_preview.h"

using namespace eyetooth;

namespace {

double area(const std::vector<glm::vec3>& p, const std::vector<uint32_t>& idx) {
  double a = 0.0;
  for (size_t t = 0; t + 2 < idx.size(); t += 3)
    a += 0.5 * double(glm::length(glm::cross(p[idx[t + 1]] - p[idx[t]], p[idx[t + 2]] - p[idx[t]])));
  return a;
}

}  // namespace

TEST(MeshPreview, AMeshOfFewTrianglesHasNone) {
  const MeshData sphere = makeUvSphere(1.0f, 64, 32);
  EXPECT_TRUE(previewTriangles(sphere.positions, sphere.indices).empty());
  EXPECT_TRUE(previewTriangles(sphere.positions, sphere.indices, sphere.indices.size() / 3).empty());
}

TEST(MeshPreview, ABigSphereKeepsItsSurfaceInAboutTheAskedTriangles) {
  const MeshData sphere = makeUvSphere(10.0f, 640, 320);  // ~409k triangles
  const size_t full = sphere.indices.size() / 3;
  ASSERT_GT(full, kPreviewMinTriangles);
  const std::vector<uint32_t> preview = previewTriangles(sphere.positions, sphere.indices, 20000);
  ASSERT_FALSE(preview.empty());
  ASSERT_EQ(preview.size() % 3, 0u);
  const size_t n = preview.size() / 3;
  std::printf("preview: %zu of %zu triangles\n", n, full);
  // A UV sphere is not evenly tessellated (its poles are dense): a factor of 2 either way.
  EXPECT_GT(n, 10000u);
  EXPECT_LT(n, 40000u);

  std::set<std::tuple<uint32_t, uint32_t, uint32_t>> seen;
  size_t outward = 0;
  for (size_t t = 0; t < preview.size(); t += 3) {
    const uint32_t a = preview[t], b = preview[t + 1], c = preview[t + 2];
    ASSERT_LT(a, sphere.positions.size());
    ASSERT_LT(b, sphere.positions.size());
    ASSERT_LT(c, sphere.positions.size());
    ASSERT_TRUE(a != b && b != c && a != c) << "a collapsed triangle at " << t / 3;
    // Each triangle once, whichever corner it starts at.
    const uint32_t m = std::min({a, b, c});
    const auto key = m == a ? std::make_tuple(a, b, c) : m == b ? std::make_tuple(b, c, a) : std::make_tuple(c, a, b);
    EXPECT_TRUE(seen.insert(key).second) << "triangle " << t / 3 << " repeats";
    const glm::vec3 pa = sphere.positions[a], pb = sphere.positions[b], pc = sphere.positions[c];
    outward += glm::dot(glm::cross(pb - pa, pc - pa), pa + pb + pc) > 0.0f;
  }
  // The winding of the full mesh (outward on this sphere) is kept.
  const glm::vec3 p0 = sphere.positions[sphere.indices[3 * (full / 2)]], p1 = sphere.positions[sphere.indices[3 * (full / 2) + 1]],
                  p2 = sphere.positions[sphere.indices[3 * (full / 2) + 2]];
  const bool fullOutward = glm::dot(glm::cross(p1 - p0, p2 - p0), p0 + p1 + p2) > 0.0f;
  EXPECT_GT(fullOutward ? outward : n - outward, n * 99 / 100) << "orientation lost";
  // The same surface: its area within 3 % of the full mesh's (4π r², less the chords').
  const double fullArea = area(sphere.positions, sphere.indices), previewArea = area(sphere.positions, preview);
  EXPECT_NEAR(previewArea / fullArea, 1.0, 0.03) << previewArea << " vs " << fullArea;
}

TEST(MeshPreview, IndicesOutOfRangeAreSkippedNotRead) {
  MeshData sphere = makeUvSphere(1.0f, 400, 200);
  // Non-finite positions (a damaged file) and unused vertices far away are no trouble either.
  for (size_t v = 1000; v < 1010; ++v) sphere.positions[v] = glm::vec3(NAN, INFINITY, 0.0f);
  sphere.positions.push_back(glm::vec3(1e30f));
  const uint32_t bad = uint32_t(sphere.positions.size()) + 5;
  sphere.indices.insert(sphere.indices.begin(), {0, bad, 1});
  sphere.indices.push_back(2);  // a trailing partial triangle
  const std::vector<uint32_t> preview = previewTriangles(sphere.positions, sphere.indices, 10000);
  ASSERT_FALSE(preview.empty());
  for (uint32_t i : preview) ASSERT_LT(i, sphere.positions.size());
}

// A fold whose two walls are closer than a cell (the inside of the lips, a subdivided head's
// mouth): one connected surface, but the walls face apart, and no preview triangle may join them
// (vertex clustering alone closed the mouth).
TEST(MeshPreview, AFoldsWallsCloserThanACellStayApart) {
  const int n = 300;           // vertices along each side of a wall
  const float gap = 0.004f;    // between the walls; the cell is ~0.03 for this target
  MeshData fold;
  auto wall = [&](float z) {
    const uint32_t base = uint32_t(fold.positions.size());
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) fold.positions.push_back({float(i) / (n - 1), float(j) / (n - 1), z});
    return base;
  };
  const uint32_t a = wall(0.5f * gap), b = wall(-0.5f * gap);
  auto at = [&](uint32_t base, int i, int j) { return base + uint32_t(j * n + i); };
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      // Wall a faces +z, wall b -z.
      fold.indices.insert(fold.indices.end(), {at(a, i, j), at(a, i + 1, j), at(a, i + 1, j + 1), at(a, i, j), at(a, i + 1, j + 1), at(a, i, j + 1)});
      fold.indices.insert(fold.indices.end(), {at(b, i, j), at(b, i + 1, j + 1), at(b, i + 1, j), at(b, i, j), at(b, i, j + 1), at(b, i + 1, j + 1)});
    }
  for (int i = 0; i + 1 < n; ++i)  // the bottom joining them (faces -y): one connected surface
    fold.indices.insert(fold.indices.end(), {at(a, i, 0), at(b, i, 0), at(b, i + 1, 0), at(a, i, 0), at(b, i + 1, 0), at(a, i + 1, 0)});
  const std::vector<uint32_t> preview = previewTriangles(fold.positions, fold.indices, 4000);
  ASSERT_FALSE(preview.empty());
  EXPECT_LT(preview.size() / 3, fold.indices.size() / 3 / 10) << "the walls were hardly reduced";
  size_t bridges = 0;
  for (size_t t = 0; t < preview.size(); t += 3) {
    bool onA = false, onB = false;
    for (int k = 0; k < 3; ++k) {
      const glm::vec3 p = fold.positions[preview[t + size_t(k)]];
      if (p.y < 0.05f) continue;  // the bottom's neighbourhood joins them, as the full mesh does
      (p.z > 0.0f ? onA : onB) = true;
    }
    bridges += onA && onB;
  }
  EXPECT_EQ(bridges, 0u) << "preview triangles join the fold's two walls";
  // Its open edges (where a neighbouring part would join: the face's border with the back of the
  // head) keep every vertex, so that the two parts' previews meet without a crack.
  std::set<uint32_t> used(preview.begin(), preview.end());
  size_t missing = 0;
  for (uint32_t base : {a, b})
    for (int k = 0; k < n; ++k)
      for (uint32_t v : {at(base, 0, k), at(base, n - 1, k), at(base, k, n - 1)}) missing += !used.count(v);
  EXPECT_EQ(missing, 0u) << "vertices of the open edges left out of the preview";
}
