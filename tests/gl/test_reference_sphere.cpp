// GPU renderer against the CPU reference (render/core/cpu_reference.h) on the
// reference sphere: point and directional lights, both diffuse models, several k and i.
#include <gtest/gtest.h>

#include "render/core/camera.h"
#include "render/core/cpu_reference.h"
#include "render/core/params.h"
#include "render/core/preset.h"
#include "render/core/shading.h"
#include "tests/gl_test.h"
#include "tests/test_looks.h"
#include "tests/image_compare.h"

using namespace eyetooth;
using eyetooth::test::CompareOptions;
using eyetooth::test::compareImages;

namespace {

constexpr int kSize = 96;


}  // namespace

struct SphereCase {
  const char* name;
  std::vector<std::string> overrides;
};

void PrintTo(const SphereCase& c, std::ostream* os) { *os << c.name; }

class ReferenceSphere : public test::GlTest, public ::testing::WithParamInterface<SphereCase> {};

TEST_P(ReferenceSphere, MatchesCpuReference) {
  Look look = test::sphereLook();
  look.setI(P::post_tonemap, 0);
  look.setI(P::env_enabled, 0);  // point lights only; environment light: test_environment.cpp
  look.setV3(P::surface_diffuse_albedo, {0.25f, 0.2f, 0.15f});
  for (auto& o : GetParam().overrides) ASSERT_EQ(applyOverride(o, look), "") << o;
  Renderer r(shaders());
  r.render(look, kSize, kSize);
  const Image gpu = r.readLinear(look);
  const Image cpu = renderReferenceSphere(look, kSize, kSize);
  const auto mask = test::sphereInteriorMask(look, kSize, kSize);
  CompareOptions opt;
  // Relative 3% with a floor of 0.01: the GPU shades a 256x128 tessellation with
  // interpolated normals into an RGBA16F target (2^-11 relative precision) in
  // float; the reference is an analytic sphere in double. Sharp lobes (k = 800)
  // move by a fraction of a pixel, so up to 1% of interior pixels may exceed it.
  opt.relative = true;
  opt.relativeFloor = 0.01f;
  opt.failThreshold = 0.03f;
  opt.maxFailFraction = 0.01f;
  auto res = compareImages(gpu, cpu, opt, std::string("reference_sphere_") + GetParam().name, &mask);
  EXPECT_TRUE(res.pass) << res.summary();
}

INSTANTIATE_TEST_SUITE_P(
    Lights, ReferenceSphere,
    ::testing::Values(
        SphereCase{"soft_terminator_k50", {}},
        SphereCase{"lambert_k50", {"shading.diffuse_model=lambert"}},
        SphereCase{"soft_k10_ior133", {"surface.specular_exponent=10", "surface.ior=1.33"}},
        SphereCase{"soft_k800_ior14", {"surface.specular_exponent=800"}},
        SphereCase{"point_light_k100", {"light0.type=point", "light0.position=2,1.5,3", "light0.intensity=12",
                                        "surface.specular_exponent=100"}},
        SphereCase{"two_lights_exposure", {"light1.enabled=true", "light1.position=-2,0,2", "light1.intensity=5",
                                           "post.exposure=1"}},
        SphereCase{"backlit_terminator", {"light0.position=0,0.3,-1"}},
        SphereCase{"physical_light_specular", {"shading.light_specular=physical", "surface.specular_exponent=100"}}),
    [](const ::testing::TestParamInfo<SphereCase>& i) { return std::string(i.param.name); });

using RendererGl = test::GlTest;

TEST_F(RendererGl, ReferenceSceneIsExactlyDPlusS) {
  // The documented reference scene (docs/REFERENCE_SCENE.md): pixel = D + S.
  Look look = test::sphereLook();
  ASSERT_NO_THROW(loadPresetFile(EYETOOTH_SOURCE_DIR "/presets/reference-sphere.json", look));
  Renderer r(shaders());
  r.render(look, 64, 64);
  const Image gpu = r.readLinear(look);
  // centre pixel: n = (0,0,1) (nearly), v = (0,0,1); l = normalize(1,1,1)
  const Image cpu = renderReferenceSphere(look, 64, 64);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(gpu.at(32, 32)[c], cpu.at(32, 32)[c], 0.01 * cpu.at(32, 32)[c] + 1e-4);
  EXPECT_EQ(gpu.at(0, 0)[0], 0.0f);  // black background
}

TEST_F(RendererGl, RejectsImpossibleSizes) {
  Renderer r(shaders());
  Look look = test::sphereLook();
  EXPECT_THROW(r.render(look, 0, 10), std::runtime_error);
  EXPECT_THROW(r.render(look, 10, kMaxImageDim + 1), std::runtime_error);
}

TEST_F(RendererGl, DisplayIsToneMappedSrgb) {
  Look look = test::sphereLook();
  look.setI(P::post_tonemap, 0);
  Renderer r(shaders());
  r.render(look, 32, 32);
  const Image lin = r.readLinear(look), disp = r.readDisplay();
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(disp.at(16, 16)[c], shading::srgbEncode(lin.at(16, 16)[c]), 1.0 / 255 + 1e-3);
}
