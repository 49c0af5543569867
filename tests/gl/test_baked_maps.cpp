// The Virtual Light Stage's maps in the renderer (render/core/baked_maps.h): the default head uses
// the shipped bake for skin, teeth, gums and irises; bake.use = false is the unbaked shading
// (the A/B), and the maps change exactly the parts they belong to.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "render/core/baked_maps.h"
#include "render/core/params.h"
#include "render/core/preset.h"
#include "render/core/scene_parts.h"
#include "render/gl/renderer.h"
#include "tests/gl_test.h"

namespace eyetooth {
namespace {

using BakedMaps = test::GlTest;

struct Frame {
  Image linear, material;
};

Frame renderHead(Renderer& r, const Look& look, int w, int h) {
  r.render(look, w, h);
  return {r.readLinear(look), r.readAov(Aov::MaterialId, look)};
}

// Mean |a - b| over the pixels of material `id` (in both frames), and their count.
double meanDifference(const Frame& a, const Frame& b, int id, int* count) {
  double d = 0.0;
  int n = 0;
  for (int y = 0; y < a.linear.height; ++y)
    for (int x = 0; x < a.linear.width; ++x) {
      if (int(a.material.at(x, y)[0] + 0.5f) != id || int(b.material.at(x, y)[0] + 0.5f) != id) continue;
      ++n;
      for (int c = 0; c < 3; ++c) d += std::abs(a.linear.at(x, y)[c] - b.linear.at(x, y)[c]);
    }
  *count = n;
  return n ? d / n : 0.0;
}

TEST_F(BakedMaps, TheDefaultHeadUsesTheShippedBakeOnEveryBakedPart) {
  SceneBuilder b;
  const Look look;
  const SceneParts& s = b.build(look);
  EXPECT_NE(s.bakeNote.find("baked"), std::string::npos) << s.bakeNote;
  auto slots = [&](const std::string& part) {
    for (const ScenePart& p : s.parts)
      if (p.name == part) return p.textures.size();
    return size_t(0);
  };
  EXPECT_EQ(slots("M_Face"), 4u);
  EXPECT_EQ(slots("M_Teeth"), 4u);
  EXPECT_EQ(slots("M_GumsTongue"), 4u);
  for (const char* eye : {"M_IrisLeft", "M_IrisRight", "M_ScleraLeft", "M_ScleraRight"}) EXPECT_EQ(slots(eye), 1u) << eye;
  for (const ScenePart& p : s.parts)
    for (const auto& [slot, ref] : p.textures) EXPECT_TRUE(std::filesystem::is_regular_file(ref.path)) << ref.path;
  // Off: nothing attached (the unbaked look of the A/B view).
  Look off;
  off.setI(P::bake_use, 0);
  SceneBuilder b2;
  const SceneParts& s2 = b2.build(off);
  EXPECT_TRUE(s2.bakeNote.empty());
  for (const ScenePart& p : s2.parts) EXPECT_TRUE(p.textures.empty()) << p.name;
}

TEST_F(BakedMaps, TheMapsChangeSkinTeethAndIrisesAndNothingElse) {
  Look look;
  look.setI(P::eye_texture_size, 256);
  look.setI(P::shadow_resolution, 512);
  Renderer r(shaders());
  const Frame on = renderHead(r, look, 320, 180);
  look.setI(P::bake_use, 0);
  const Frame off = renderHead(r, look, 320, 180);
  int n = 0;
  // Skin: the baked diffuse normals soften the shading everywhere. Mean |change| over skin pixels,
  // linear radiance: 0.003 is about 1 % of a lit skin pixel (~0.3), far above llvmpipe's noise (0).
  const double skin = meanDifference(on, off, ET_MATERIAL_SKIN, &n);
  EXPECT_GT(n, 10000);
  EXPECT_GT(skin, 0.003) << "skin";
  EXPECT_GT(meanDifference(on, off, ET_MATERIAL_TEETH, &n), 0.002) << "teeth";
  EXPECT_GT(n, 50);
  // Lashes and the background do not take maps: bit-identical.
  EXPECT_EQ(meanDifference(on, off, ET_MATERIAL_EYELASHES, &n), 0.0);
  EXPECT_EQ(meanDifference(on, off, ET_MATERIAL_NONE, &n), 0.0);
  EXPECT_GT(n, 100);
}

TEST_F(BakedMaps, TheIrisMapChangesTheIrisInAnEyeCloseUp) {
  Look look;
  ASSERT_NO_THROW(loadPresetFile(std::string(EYETOOTH_SOURCE_DIR) + "/presets/head-eye-closeup.json", look));
  look.setI(P::eye_texture_size, 256);
  look.setI(P::shadow_resolution, 512);
  // Only the irises baked: the eye parts' normal_iris slot from the shipped bake, nothing else.
  std::string err;
  const auto m = readBakeManifest(shippedBakeDir(), &err);
  ASSERT_TRUE(m) << err;
  Look irisOnly = look;
  irisOnly.setI(P::bake_use, 0);
  for (const BakedPart& p : m->parts)
    for (const auto& [slot, file] : p.textures)
      if (slot == "normal_iris") irisOnly.parts[p.part].textures[slot] = file;
  Renderer r(shaders());
  look.setI(P::bake_use, 0);
  const Frame off = renderHead(r, look, 240, 160);
  const Frame on = renderHead(r, irisOnly, 240, 160);
  int n = 0;
  const double eye = meanDifference(on, off, ET_MATERIAL_SCLERA, &n) + meanDifference(on, off, ET_MATERIAL_IRIS, &n);
  EXPECT_GT(eye, 0.0005);
  EXPECT_EQ(meanDifference(on, off, ET_MATERIAL_SKIN, &n), 0.0);  // the skin is untouched
  EXPECT_GT(n, 500);
}

}  // namespace
}  // namespace eyetooth
