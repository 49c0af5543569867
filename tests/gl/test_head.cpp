// The default scene on the GPU: the shipped ICT head renders headless, its material AOV
// holds each part's shading-model id, overlays leave the material target alone, and a
// mesh that cannot be loaded throws without disturbing the renderer.
#include <gtest/gtest.h>

#include <map>

#include "render/core/params.h"
#include "render/core/framing.h"
#include "render/core/preset.h"
#include "render/core/scene_parts.h"
#include "tests/gl_test.h"
#include "tests/test_looks.h"

using namespace eyetooth;

class HeadGl : public test::GlTest {};

TEST_F(HeadGl, DefaultHeadMaterialAovHoldsSkinEyesTeethAndGums) {
  Look look;  // the defaults: the ICT head, smiling, framed on the face
  look.setI(P::eye_texture_size, 256);
  Renderer r(shaders());
  r.render(look, 320, 180);
  auto n = test::materialCounts(r.readAov(Aov::MaterialId, look));
  EXPECT_GT(n[ET_MATERIAL_SKIN], 320 * 180 / 5);
  EXPECT_GT(n[ET_MATERIAL_SCLERA], 20);
  EXPECT_GT(n[ET_MATERIAL_IRIS], 20);
  EXPECT_GT(n[ET_MATERIAL_TEETH], 20);
  EXPECT_GT(n[ET_MATERIAL_GUMS], 0);
  EXPECT_GT(n[ET_MATERIAL_NONE], 0);  // background around the head
  // Overlays (eye occlusion, tear film) never write the material target.
  EXPECT_EQ(n[ET_MATERIAL_EYE_OCCLUSION], 0);
  EXPECT_EQ(n[ET_MATERIAL_TEAR_FILM], 0);
  EXPECT_TRUE(r.sceneWarnings().empty());
}

TEST_F(HeadGl, PartOverrideChangesTheMaterialAovAndHidingRemovesThePart) {
  Look look;
  look.setI(P::eye_texture_size, 256);
  Renderer r(shaders());
  ASSERT_EQ(applyOverride("parts.M_Teeth.model=generic", look), "");
  r.render(look, 320, 180);
  auto n = test::materialCounts(r.readAov(Aov::MaterialId, look));
  EXPECT_EQ(n[ET_MATERIAL_TEETH], 0);
  EXPECT_GT(n[ET_MATERIAL_GENERIC], 20);
  ASSERT_EQ(applyOverride("parts.M_Face.visible=false", look), "");
  r.render(look, 320, 180);
  auto m = test::materialCounts(r.readAov(Aov::MaterialId, look));
  EXPECT_LT(m[ET_MATERIAL_SKIN], n[ET_MATERIAL_SKIN] / 2);  // the back of the head still shows
}

TEST_F(HeadGl, BlendshapeWeightsMoveTheMouth) {
  Look look;
  look.setI(P::eye_texture_size, 256);
  Renderer r(shaders());
  r.render(look, 320, 180);
  const int smiling = test::materialCounts(r.readAov(Aov::MaterialId, look))[ET_MATERIAL_TEETH];
  for (auto& [name, w] : look.blendshapes) w = 0.0f;  // neutral: the lips close over the teeth
  r.render(look, 320, 180);
  const int neutral = test::materialCounts(r.readAov(Aov::MaterialId, look))[ET_MATERIAL_TEETH];
  EXPECT_GT(smiling, 4 * std::max(neutral, 1));
}

TEST_F(HeadGl, AMeshThatCannotBeLoadedThrowsAndTheRendererStillWorks) {
  Renderer r(shaders());
  Look good;
  good.setI(P::eye_texture_size, 256);
  r.render(good, 64, 36);
  Look bad = good;
  bad[P::scene_mesh].path = "/nonexistent/head.obj";
  try {
    r.render(bad, 64, 36);
    FAIL() << "expected an error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/head.obj"), std::string::npos) << e.what();
  }
  r.render(good, 64, 36);  // the previous scene still renders
  EXPECT_GT(test::materialCounts(r.readAov(Aov::MaterialId, good))[ET_MATERIAL_SKIN], 100);
}

// The eye-occlusion shell darkens only the eyeball below it (stencil), never the skin of the
// lids and corners that the shell also covers.
TEST_F(HeadGl, EyeOcclusionDarkensTheEyeAndNeverTheSkin) {
  Look with;
  with.setI(P::eye_texture_size, 256);
  with.setI(P::post_tonemap, 0);
  Renderer r(shaders());
  SceneBuilder b;
  ASSERT_EQ(applyView(b.build(with), "eye_right", 1.0f, with), "");
  r.render(with, 160, 160);
  const Image a = r.readLinear(with), mat = r.readAov(Aov::MaterialId, with);
  Look without = with;
  ASSERT_EQ(applyOverride("parts.M_EyeOcclusion.visible=false", without), "");
  ASSERT_EQ(applyOverride("parts.M_EyeBlend.visible=false", without), "");
  r.render(without, 160, 160);
  const Image b2 = r.readLinear(without);
  int skinSame = 0, skinDiff = 0, eyeDarker = 0;
  for (int y = 0; y < 160; ++y)
    for (int x = 0; x < 160; ++x) {
      const int m = int(mat.at(x, y)[0] + 0.5f);
      const float* p = a.at(x, y);
      const float* q = b2.at(x, y);
      const bool same = p[0] == q[0] && p[1] == q[1] && p[2] == q[2];
      if (m == ET_MATERIAL_SKIN) (same ? skinSame : skinDiff)++;
      if ((m == ET_MATERIAL_SCLERA || m == ET_MATERIAL_IRIS) && p[0] < q[0] * 0.98f) ++eyeDarker;
    }
  EXPECT_GT(skinSame, 1000);
  EXPECT_EQ(skinDiff, 0);
  EXPECT_GT(eyeDarker, 50);
}
