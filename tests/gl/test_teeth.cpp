// The teeth on the GPU: a small golden image under a point light.
#include <gtest/gtest.h>

#include "render/core/params.h"
#include "render/core/preset.h"
#include "tests/gl_test.h"
#include "tests/golden.h"

using namespace eyetooth;

using TeethGl = test::GlTest;

TEST_F(TeethGl, GoldenUnderPointLight) {
  auto res = test::renderAndCompareGolden(shaders(), "teeth-point-light", 128, 96);
  EXPECT_TRUE(res.pass) << res.summary();
}

TEST_F(TeethGl, AovsAreConsistentWithTheBeauty) {
  Look look;
  ASSERT_NO_THROW(loadPresetFile(EYETOOTH_SOURCE_DIR "/tests/golden/teeth-point-light.json", look));
  look.setI(P::ao_enabled, 0);  // with AO off, beauty = diffuse + specular exactly
  Renderer r(shaders());
  r.render(look, 64, 48);
  const Image beauty = r.readLinear(look), d = r.readAov(Aov::Diffuse, look), s = r.readAov(Aov::Specular, look);
  const Image m = r.readAov(Aov::MaterialId, look), z = r.readAov(Aov::Depth, look);
  int teeth = 0, gums = 0;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) {
      const int id = int(std::lround(m.at(x, y)[0]));
      if (id == 0) continue;  // background: beauty is background.color, the AOVs are empty
      // half-float targets: 2^-11 relative per value
      for (int c = 0; c < 3; ++c)
        ASSERT_NEAR(beauty.at(x, y)[c], d.at(x, y)[c] + s.at(x, y)[c], 2e-3f * (1 + beauty.at(x, y)[c]));
      teeth += id == 3;
      gums += id == 4;
      EXPECT_GT(z.at(x, y)[0], 50.0f);  // covered pixels only (background skipped above); the camera is ~90 mm away
    }
  EXPECT_GT(teeth, 200);
  EXPECT_GT(gums, 200);
}
