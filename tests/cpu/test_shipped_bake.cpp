// The Virtual Light Stage maps shipped with the ICT head (assets/ict-facekit/baked/, made by
// scripts/bake-ict-head.sh) are what the baker makes: the face is re-baked at the settings the
// manifest records and compared with the shipped 8-bit maps.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "render/core/atomic_file.h"
#include "render/core/baked_maps.h"
#include "render/core/image.h"
#include "render/core/params.h"
#include "render/core/scene_parts.h"
#include "render/offline/light_stage.h"
#include "render/offline/ray_scene.h"

namespace eyetooth {
namespace {

TEST(ShippedBake, TheFaceMapsMatchAFreshBakeAtTheRecordedSettings) {
  const std::string dir = shippedBakeDir();
  std::string err;
  const auto manifest = readBakeManifest(dir, &err);
  ASSERT_TRUE(manifest) << err;
  const nlohmann::json j = nlohmann::json::parse(readFile(dir + "/bake.json"));
  const auto& st = j.at("settings");
  Look look;  // the default look: the pose the shipped maps were baked in
  LightStageSettings s = LightStageSettings::fromLook(look);
  s.size = st.at("size");
  s.samples = st.at("samples");
  s.seed = st.at("seed");
  s.bounces = st.at("bounces");
  s.scattering = st.at("scattering");
  s.detailScaleMm = st.at("detail_scale_mm");
  s.detailStrength = st.at("detail_strength");
  s.gutter = st.at("gutter");
  SceneBuilder builder;
  const SceneParts& scene = builder.build(look);
  int face = -1;
  for (size_t i = 0; i < scene.parts.size(); ++i)
    if (scene.parts[i].name == "M_Face") face = int(i);
  ASSERT_GE(face, 0);
  const BakedPart* shipped = manifest->find("M_Face");
  ASSERT_NE(shipped, nullptr);
  RayScene rays(scene);
  const LightStageMaps m = bakePart(scene, rays, face, look, s);
  const char* slots[4] = {"normal_diffuse_r", "normal_diffuse_g", "normal_diffuse_b", "normal_specular"};
  for (int i = 0; i < 4; ++i) {
    const Image want = readImage(shipped->textures.at(slots[i]));
    const Image& got = i < 3 ? m.normalDiffuse[i] : m.normalSpecular;
    ASSERT_EQ(want.width, got.width) << slots[i];
    ASSERT_EQ(want.height, got.height) << slots[i];
    // 8-bit on disk: compare in 1/255 steps. Bit-identical on one machine; another CPU (Embree's
    // ISA) may move a grazing ray, so allow 1 % of texels beyond 2 steps, and a mean under 0.5.
    size_t far = 0;
    double sum = 0.0;
    const size_t n = size_t(got.width) * got.height;
    for (size_t k = 0; k < n; ++k)
      for (int c = 0; c < 3; ++c) {
        const double d = std::abs(std::round(double(got.pixels[k * 3 + c]) * 255.0) -
                                  std::round(double(want.pixels[k * 4 + c]) * 255.0));
        sum += d;
        if (d > 2.0) ++far;
      }
    EXPECT_LT(double(far), 0.01 * double(n) * 3) << slots[i];
    EXPECT_LT(sum / double(n * 3), 0.5) << slots[i];
  }
}

}  // namespace
}  // namespace eyetooth
