// The Virtual Light Stage (render/offline/light_stage.h): analytic checks of the baked hybrid
// normals on small synthetic scenes — convex sphere, concave groove, scattering per channel —
// determinism, gutters, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "render/core/baked_maps.h"
#include "render/core/mesh_import.h"
#include "render/core/params.h"
#include "render/core/scene_parts.h"
#include "render/offline/bake_output.h"
#include "render/offline/light_stage.h"
#include "render/offline/media.h"
#include "render/offline/ray_scene.h"

namespace eyetooth {
namespace {

namespace fs = std::filesystem;

SceneParts oneMesh(MeshData mesh, ShadingModel model) {
  SceneParts s;
  ScenePart p;
  p.name = "P";
  p.model = model;
  p.mesh = std::make_shared<MeshData>(std::move(mesh));
  s.parts.push_back(p);
  return s;
}

// A square of side `side` mm in the xy plane facing +z, UV = (x, y) / side + 0.5, with a trench
// along y of `depth` mm and half-width `halfWidth` mm (a cosine profile); n x n quads.
MeshData groove(float side, float depth, float halfWidth, int n) {
  MeshData m;
  auto height = [&](float x) { return std::abs(x) < halfWidth ? -depth * 0.5f * (1.0f + std::cos(3.14159265f * x / halfWidth)) : 0.0f; };
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const float x = (float(i) / n - 0.5f) * side, y = (float(j) / n - 0.5f) * side;
      m.positions.push_back({x, y, height(x)});
      m.uvs.push_back({float(i) / n, float(j) / n});
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const uint32_t a = uint32_t(j * (n + 1) + i), b = a + 1, c = a + uint32_t(n + 1), d = c + 1;
      m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
    }
  computeNormals(m);
  computeTangents(m);
  return m;
}

float angleDeg(const glm::vec3& a, const glm::vec3& b) {
  return glm::degrees(std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0f, 1.0f)));
}

glm::vec3 decode(const Image& im, int x, int y) {
  const float* p = im.at(x, y);
  return glm::normalize(glm::vec3(p[0], p[1], p[2]) * 2.0f - 1.0f);
}

LightStageSettings quick(int size, int samples) {
  LightStageSettings s;
  s.size = size;
  s.samples = samples;
  s.gutter = 2;
  return s;
}

TEST(LightStage, ConvexSphereWithoutScatteringGivesTheGeometryNormals) {
  // Nothing occludes a convex sphere: the centroid of its reflectance function is its normal.
  SceneParts s = oneMesh(makeUvSphere(10.0f, 96, 48), ShadingModel::Generic);
  RayScene rays(s);
  const Look look;
  const LightStageMaps m = bakePart(s, rays, 0, look, quick(64, 64));
  UvLayout L;
  ASSERT_EQ(rasterizeUvLayout(*s.parts[0].mesh, glm::mat4(1.0f), 64, L), "");
  double sum[3] = {0, 0, 0};
  int n = 0;
  for (int y = 4; y < 60; ++y)  // away from the poles' degenerate rows
    for (int x = 0; x < 64; ++x) {
      if (L.prim[L.index(x, y)] < 0) continue;
      for (int c = 0; c < 3; ++c) sum[c] += angleDeg(decode(m.normalDiffuse[c], x, y), glm::vec3(0, 0, 1));
      ++n;
    }
  ASSERT_GT(n, 2000);
  for (int c = 0; c < 3; ++c) EXPECT_LT(sum[c] / n, 2.0) << "channel " << c;
  // No scattering medium on a generic surface, and the uniform image is the albedo.
  EXPECT_FALSE(m.medium.scatters);
  const glm::vec3 a = bakeAlbedo(ShadingModel::Generic, look);
  EXPECT_NEAR(m.uniform.at(32, 32)[0], a.x, 0.01);
}

TEST(LightStage, GrooveNormalsBendTowardTheOpeningAndTheGrooveIsDarker) {
  SceneParts s = oneMesh(groove(40.0f, 10.0f, 6.0f, 80), ShadingModel::Generic);
  RayScene rays(s);
  LightStageSettings st = quick(80, 64);
  st.bounces = 0;
  const LightStageMaps m = bakePart(s, rays, 0, Look(), st);
  UvLayout L;
  ASSERT_EQ(rasterizeUvLayout(*s.parts[0].mesh, glm::mat4(1.0f), 80, L), "");
  // On the groove's walls the world-space baked normal leans further towards +z (the opening)
  // than the geometric normal.
  int walls = 0, bent = 0;
  for (int x = 0; x < 80; ++x) {
    const size_t k = L.index(x, 40);
    const glm::vec3 ng = L.normal[k];
    // Wall texels well inside the trench (the rim is convex and sees the whole sky).
    if (L.prim[k] < 0 || angleDeg(ng, glm::vec3(0, 0, 1)) < 15.0f || L.position[k].z > -3.0f) continue;
    const glm::vec3 t = L.tangent[k], b = glm::cross(ng, t) * L.bitangentSign[k];
    const glm::vec3 nt = decode(m.normalDiffuse[1], x, 40);
    const glm::vec3 nw = t * nt.x + b * nt.y + ng * nt.z;
    ++walls;
    if (angleDeg(nw, glm::vec3(0, 0, 1)) < angleDeg(ng, glm::vec3(0, 0, 1)) - 3.0f) ++bent;
  }
  ASSERT_GT(walls, 8);
  EXPECT_EQ(bent, walls);
  // Uniform light: the floor of the groove (x = 0) sees less of the sphere than the flat top.
  EXPECT_LT(m.uniform.at(40, 40)[1], 0.6f * m.uniform.at(4, 40)[1]);
}

TEST(LightStage, ScatteringSmoothsRedMoreThanBlue) {
  // Skin with pore detail on a flat 20 mm square at 0.16 mm texels: the detail moves the
  // irradiance at pore scale; red light diffuses ~0.7 mm, blue ~0.15 mm, so red's normals vary
  // less from texel to texel than blue's.
  SceneParts s = oneMesh(groove(20.0f, 0.0f, 1.0f, 20), ShadingModel::Skin);
  RayScene rays(s);
  LightStageSettings st = quick(128, 16);
  st.detailStrength = 3.0;
  st.detailScaleMm = 0.6;  // 3.8 texels: resolved, so applied
  const LightStageMaps m = bakePart(s, rays, 0, Look(), st);
  ASSERT_TRUE(m.medium.scatters);
  EXPECT_GT(m.profileD.x, 2.0 * m.profileD.z);
  double hf[3] = {0, 0, 0};
  for (int c = 0; c < 3; ++c)
    for (int y = 8; y < 120; ++y)
      for (int x = 8; x < 119; ++x) {
        const glm::vec3 a = decode(m.normalDiffuse[c], x, y), b = decode(m.normalDiffuse[c], x + 1, y);
        hf[c] += double(glm::dot(a - b, a - b));
      }
  EXPECT_LT(hf[0], 0.5 * hf[2]) << "red " << hf[0] << " blue " << hf[2];
  EXPECT_LT(hf[1], hf[2]);
  // The specular normal keeps the full detail: it varies more than any diffuse channel.
  double hs = 0;
  for (int y = 8; y < 120; ++y)
    for (int x = 8; x < 119; ++x) {
      const glm::vec3 a = decode(m.normalSpecular, x, y), b = decode(m.normalSpecular, x + 1, y);
      hs += double(glm::dot(a - b, a - b));
    }
  EXPECT_GT(hs, hf[2]);
}

TEST(LightStage, TheSameSeedGivesTheSameMapsOnAnyNumberOfThreads) {
  SceneParts s = oneMesh(groove(40.0f, 6.0f, 8.0f, 40), ShadingModel::Skin);
  RayScene rays(s);
  LightStageSettings a = quick(48, 8);
  a.threads = 1;
  LightStageSettings b = a;
  b.threads = 3;
  const LightStageMaps m1 = bakePart(s, rays, 0, Look(), a), m2 = bakePart(s, rays, 0, Look(), b);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(m1.normalDiffuse[c].pixels, m2.normalDiffuse[c].pixels);
  EXPECT_EQ(m1.uniform.pixels, m2.uniform.pixels);
  LightStageSettings c = a;
  c.seed = 2;
  const LightStageMaps m3 = bakePart(s, rays, 0, Look(), c);
  EXPECT_NE(m1.normalDiffuse[0].pixels, m3.normalDiffuse[0].pixels);
}

TEST(LightStage, GuttersCarryTheIslandsValuesOutward) {
  // Half the square in UV: texels just outside the island take its values, far ones stay flat.
  MeshData g = groove(40.0f, 6.0f, 8.0f, 40);
  for (auto& uv : g.uvs) uv.x *= 0.5f;
  SceneParts s = oneMesh(std::move(g), ShadingModel::Generic);
  RayScene rays(s);
  LightStageSettings st = quick(64, 8);
  st.gutter = 4;
  const LightStageMaps m = bakePart(s, rays, 0, Look(), st);
  // The island covers texels 0..31; 31 is baked, 33 (2 out) carries its neighbours' value.
  const float inside = m.uniform.at(31, 20)[0];
  EXPECT_GT(inside, 0.0f);
  EXPECT_NEAR(m.uniform.at(33, 20)[0], inside, 0.1f * inside);
  EXPECT_EQ(m.uniform.at(50, 20)[0], 0.0f);   // far out: untouched
  const float* far = m.normalDiffuse[0].at(50, 20);
  EXPECT_EQ(far[2], 1.0f);
}

TEST(LightStage, BadInputIsRefusedWithTheReason) {
  MeshData noUv = makeUvSphere(1.0f, 8, 4);
  noUv.uvs.clear();
  SceneParts s = oneMesh(noUv, ShadingModel::Skin);
  RayScene rays(s);
  try {
    bakePart(s, rays, 0, Look(), quick(16, 1));
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("part P"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no UVs"), std::string::npos) << e.what();
  }
  EXPECT_THROW(bakePart(s, rays, 3, Look(), quick(16, 1)), std::runtime_error);
  // A folder that cannot be created (below a regular file; root can write anywhere else).
  const fs::path tmp = fs::temp_directory_path() / ("et-bake-" + std::to_string(::getpid()));
  fs::create_directories(tmp);
  std::ofstream(tmp / "file") << "x";
  EXPECT_NE(prepareBakeFolder((tmp / "file" / "out").string()).find("cannot create"), std::string::npos);
  EXPECT_EQ(prepareBakeFolder((tmp / "a" / "b").string()), "");  // parents made, like Blender
  fs::remove_all(tmp);
}

TEST(LightStage, ACancelledBakeStopsAndWritesNothing) {
  SceneParts s = oneMesh(makeUvSphere(10.0f, 32, 16), ShadingModel::Generic);
  RayScene rays(s);
  std::atomic<bool> cancel{true};
  EXPECT_THROW(bakePart(s, rays, 0, Look(), quick(64, 4), {}, &cancel), BakeCancelled);
}

TEST(LightStage, WrittenBakesReadBackAsTheirManifestSays) {
  SceneParts s = oneMesh(makeUvSphere(10.0f, 32, 16), ShadingModel::Skin);
  RayScene rays(s);
  std::vector<LightStageMaps> maps{bakePart(s, rays, 0, Look(), quick(32, 4))};
  const fs::path dir = fs::temp_directory_path() / ("et-bake-out-" + std::to_string(::getpid()));
  BakeRunInfo info;
  info.key = "k";
  ASSERT_EQ(prepareBakeFolder(dir.string()), "");
  writeBake(dir.string(), maps, info);
  std::string err;
  auto m = readBakeManifest(dir.string(), &err);
  ASSERT_TRUE(m) << err;
  ASSERT_EQ(m->parts.size(), 1u);
  EXPECT_EQ(m->parts[0].model, "skin");
  for (const char* slot : {"normal_diffuse_r", "normal_diffuse_g", "normal_diffuse_b", "normal_specular"}) {
    ASSERT_TRUE(m->parts[0].textures.count(slot)) << slot;
    EXPECT_TRUE(fs::is_regular_file(m->parts[0].textures.at(slot)));
  }
  const Image r = readImage(m->parts[0].textures.at("normal_diffuse_r"));
  EXPECT_EQ(r.width, 32);
  EXPECT_NEAR(r.at(16, 16)[2], maps[0].normalDiffuse[0].at(16, 16)[2], 1e-3);  // half float
  // No manifest, no bake; a damaged one names the file.
  EXPECT_FALSE(readBakeManifest((dir / "nothing").string()));
  std::ofstream(dir / "bake.json") << "{ not json";
  EXPECT_FALSE(readBakeManifest(dir.string(), &err));
  EXPECT_NE(err.find("bake.json"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Media, ProfilesFollowTheMeasuredOptics) {
  const Look look;
  const Medium skin = mediumFor(ShadingModel::Skin, look);
  const glm::dvec3 ld = diffuseMeanFreePath(skin);
  // Red light travels furthest in skin: about a millimetre (Jensen et al. 2001 skin1: 1.1 mm).
  EXPECT_GT(ld.x, ld.y);
  EXPECT_GT(ld.y, ld.z);
  EXPECT_GT(ld.x, 0.4);
  EXPECT_LT(ld.x, 3.0);
  const DiffusionProfile p = DiffusionProfile::fromMedium(1.0, 0.5);
  EXPECT_NEAR(p.cdf(p.radiusFor(0.9)), 0.9, 1e-6);
  // The profile integrates to 1 over the plane (numerically, rings).
  double sum = 0.0;
  for (double r = 0.0005; r < 60.0 * p.d; r += 0.001) sum += 2.0 * 3.14159265358979 * r * p.eval(r) * 0.001;
  EXPECT_NEAR(sum, 1.0, 0.01);
  for (ShadingModel m : {ShadingModel::Teeth, ShadingModel::Gums, ShadingModel::Sclera})
    EXPECT_TRUE(mediumFor(m, look).scatters);
  EXPECT_FALSE(mediumFor(ShadingModel::Iris, look).scatters);
}

}  // namespace
}  // namespace eyetooth
