// The head look presets (presets/head-*.json, docs/LOOKS.md) do what their descriptions say:
// the outdoor sun sits where the sky's glow is, the studio key where the studio's key box is,
// the close-ups fill the frame with an eye or teeth, and the three skin tones get darker.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "render/core/environment.h"
#include "render/core/preset.h"
#include "tests/gl_test.h"
#include "tests/test_looks.h"

using namespace eyetooth;

namespace {

Look preset(const std::string& name) {
  Look look;
  const std::string path = std::string(EYETOOTH_SOURCE_DIR) + "/presets/" + name + ".json";
  EXPECT_NO_THROW(loadPresetFile(path, look));
  EXPECT_FALSE(look.description.empty()) << path << " says what it is for";
  look.setI(P::eye_texture_size, 256);
  return look;
}

double angleDeg(const glm::dvec3& a, const glm::dvec3& b) {
  return std::acos(glm::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0)) * 180.0 / M_PI;
}

}  // namespace

TEST(LookPresets, TheLightsStandWhereTheirEnvironmentsLightComesFrom) {
  const Look outdoor = preset("head-outdoor");
  EXPECT_EQ(outdoor.i(P::env_builtin), 1);
  EXPECT_EQ(outdoor.i(P::light0_type), 0);
  EXPECT_LT(angleDeg(glm::dvec3(outdoor.v3(P::light0_position)), kSkySunDirection), 0.5);
  EXPECT_NEAR(outdoor.f(P::light0_softness), 0.53f, 1e-4f);  // the sun's angular diameter
  const Look studio = preset("head-studio");
  EXPECT_LT(angleDeg(glm::dvec3(studio.v3(P::light0_position)), dominantLight(makeStudioEnvironment()).direction), 5.0);
}

class LookPresetsGl : public test::GlTest {};

TEST_F(LookPresetsGl, CloseUpsFillTheFrameWithTheirSubject) {
  Renderer r(shaders());
  const Look eye = preset("head-eye-closeup");
  r.render(eye, 160, 90);
  auto n = test::materialCounts(r.readAov(Aov::MaterialId, eye));
  EXPECT_GT(n[ET_MATERIAL_SCLERA] + n[ET_MATERIAL_IRIS] + n[ET_MATERIAL_CORNEA], 160 * 90 / 12);
  const Look smile = preset("head-smile-closeup");
  r.render(smile, 160, 90);
  auto m = test::materialCounts(r.readAov(Aov::MaterialId, smile));
  EXPECT_GT(m[ET_MATERIAL_TEETH], 160 * 90 / 20);
  Look usual = smile;  // the broad smile opens the lips wider than the default one
  usual.blendshapes = Look().blendshapes;
  r.render(usual, 160, 90);
  auto u = test::materialCounts(r.readAov(Aov::MaterialId, usual));
  const auto mouth = [](std::map<int, int>& c) {
    return c[ET_MATERIAL_TEETH] + c[ET_MATERIAL_GUMS] + c[ET_MATERIAL_TONGUE];
  };
  EXPECT_GT(mouth(m), 1.15 * mouth(u));
}

TEST_F(LookPresetsGl, TheThreeSkinTonesGetDarker) {
  Renderer r(shaders());
  std::vector<double> luminance;
  for (const char* name : {"head-skin-light", "head-skin-medium", "head-skin-dark"}) {
    const Look look = preset(name);
    r.render(look, 128, 72);
    const Image mat = r.readAov(Aov::MaterialId, look), d = r.readAov(Aov::Diffuse, look);
    double sum = 0.0;
    int count = 0;
    for (int y = 0; y < 72; ++y)
      for (int x = 0; x < 128; ++x)
        if (int(mat.at(x, y)[0] + 0.5f) == ET_MATERIAL_SKIN) {
          const float* p = d.at(x, y);
          sum += 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
          ++count;
        }
    ASSERT_GT(count, 1000) << name;
    luminance.push_back(sum / count);
  }
  EXPECT_GT(luminance[0], 1.3 * luminance[1]);
  EXPECT_GT(luminance[1], 1.5 * luminance[2]);
}
