// The path tracer's spec-BRDF mode (render/offline/path_tracer.h) against the raster renderer on
// the reference sphere: the same BRDFs with full visibility must give the raster's image (the
// oracle that the tracer is right), within the noise of its sample count. Label: gl.
#include <gtest/gtest.h>

#include <cmath>

#include "render/core/environment.h"
#include "render/core/params.h"
#include "render/core/scene_parts.h"
#include "render/gl/renderer.h"
#include "render/offline/path_tracer.h"
#include "tests/gl_test.h"
#include "tests/image_compare.h"
#include "tests/test_looks.h"

using namespace eyetooth;
using eyetooth::test::CompareOptions;
using eyetooth::test::compareImages;

namespace {

constexpr int kSize = 96;

Image pathTraced(const Look& look, int spp, PathSettings::Brdf brdf) {
  SceneBuilder builder;
  const SceneParts& scene = builder.build(look);
  PathSettings ps;
  ps.brdf = brdf;
  PathTracer t(scene, look, kSize, kSize, ps);
  EXPECT_TRUE(t.addSamples(spp));
  return t.beauty();
}

// Mean of the RGB channels over the mask.
double maskedMean(const Image& img, const std::vector<unsigned char>& mask) {
  double s = 0.0;
  int n = 0;
  for (int i = 0; i < img.width * img.height; ++i)
    if (mask[size_t(i)]) {
      s += (img.pixels[size_t(i) * 4] + img.pixels[size_t(i) * 4 + 1] + img.pixels[size_t(i) * 4 + 2]) / 3.0;
      ++n;
    }
  return n ? s / n : 0.0;
}

// Means over b x b blocks lying wholly inside the mask (others 0, masked out).
Image blockMeans(const Image& img, const std::vector<unsigned char>& mask, int b, std::vector<unsigned char>& blockMask) {
  Image out(img.width / b, img.height / b, 4);
  blockMask.assign(size_t(out.width) * out.height, 0);
  for (int by = 0; by < out.height; ++by)
    for (int bx = 0; bx < out.width; ++bx) {
      bool inside = true;
      double s[3] = {0, 0, 0};
      for (int y = by * b; y < (by + 1) * b; ++y)
        for (int x = bx * b; x < (bx + 1) * b; ++x) {
          inside = inside && mask[size_t(y) * img.width + x];
          for (int c = 0; c < 3; ++c) s[c] += img.at(x, y)[c];
        }
      if (!inside) continue;
      blockMask[size_t(by) * out.width + bx] = 1;
      for (int c = 0; c < 3; ++c) out.at(bx, by)[c] = float(s[c] / (b * b));
      out.at(bx, by)[3] = 1.0f;
    }
  return out;
}

}  // namespace

using PathTracerGl = test::GlTest;

TEST_F(PathTracerGl, SpecBrdfMatchesRasterOnReferenceSphereUnderTheLight) {
  // The reference sphere under its directional light, Lambert diffuse, no environment: the
  // tracer's spec mode evaluates the raster's formulas at its hits, so the only differences are
  // the tracer's pixel-area sampling (16 jittered samples against the raster's pixel centre) and
  // the raster's RGBA16F target: 3% relative with a floor of 0.05 (where the terminator's kink
  // makes the pixel's mean differ from its centre's value by ~1e-3), at most 1% of the interior
  // beyond it. Lambert only: the soft terminator lights points past the geometric terminator,
  // which full visibility shadows (by design the spec's softening is not what a ray sees).
  for (const char* model : {"lambert"}) {
    Look look = test::sphereLook();
    look.setI(P::post_tonemap, 0);
    look.setI(P::env_enabled, 0);
    look.setI(P::shading_diffuse_model, std::string(model) == "lambert" ? 1 : 0);
    look.setV3(P::surface_diffuse_albedo, {0.25f, 0.2f, 0.15f});
    Renderer r(shaders());
    r.render(look, kSize, kSize);
    const Image raster = r.readLinear(look);
    const Image traced = pathTraced(look, 16, PathSettings::Brdf::Spec);
    const auto mask = test::sphereInteriorMask(look, kSize, kSize);
    CompareOptions opt;
    opt.relative = true;
    opt.relativeFloor = 0.05f;
    opt.failThreshold = 0.03f;
    opt.maxFailFraction = 0.01f;
    const auto res = compareImages(traced, raster, opt, std::string("path_spec_sphere_") + model, &mask);
    EXPECT_TRUE(res.pass) << model << ": " << res.summary();
  }
}

TEST_F(PathTracerGl, SpecBrdfMatchesRasterOnReferenceSphereInTheEnvironment) {
  // The built-in studio lights the sphere through E_d and E_k. The raster integrates them over
  // prefiltered maps; the tracer samples the same lobes and the environment (MIS) with rays, 128
  // per pixel. Compared as means of 4x4 pixel blocks (the noise of 2048 samples, ~2%): 6%
  // relative (floor 0.02) for 95% of the interior's blocks, and the mean over the sphere within 2%.
  Look look = test::sphereLook();
  look.setI(P::post_tonemap, 0);
  look.setI(P::env_enabled, 1);
  look.setI(P::light0_enabled, 0);
  look.setI(P::shading_diffuse_model, 1);
  look.setV3(P::surface_diffuse_albedo, {0.5f, 0.4f, 0.3f});
  look.setF(P::surface_specular_exponent, 20.0f);
  Renderer r(shaders());
  r.render(look, kSize, kSize);
  const Image raster = r.readLinear(look);
  const Image traced = pathTraced(look, 128, PathSettings::Brdf::Spec);
  const auto mask = test::sphereInteriorMask(look, kSize, kSize);
  const double mr = maskedMean(raster, mask), mt = maskedMean(traced, mask);
  EXPECT_NEAR(mt / mr, 1.0, 0.02) << "raster mean " << mr << ", traced " << mt;
  std::vector<unsigned char> blockMask;
  const Image tracedBlocks = blockMeans(traced, mask, 4, blockMask), rasterBlocks = blockMeans(raster, mask, 4, blockMask);
  CompareOptions opt;
  opt.relative = true;
  opt.relativeFloor = 0.02f;
  opt.failThreshold = 0.06f;
  opt.maxFailFraction = 0.05f;
  const auto res = compareImages(tracedBlocks, rasterBlocks, opt, "path_spec_sphere_environment", &blockMask);
  EXPECT_TRUE(res.pass) << res.summary();
}

TEST_F(PathTracerGl, PupilAdaptsToTheSameLightAsTheRaster) {
  // The tracer computes the adapting radiance on the CPU (lights at the corneal apices, the
  // environment's E_d towards the face front from the map); the raster from its prefiltered
  // E_d: the same within the prefilter's accuracy (docs/ENVIRONMENT.md: ~1%).
  Look look;  // the default head
  Renderer r(shaders());
  const double gpu = r.adaptingRadiance(look);
  SceneBuilder builder;
  const SceneParts& scene = builder.build(look);
  const EnvironmentMap env = loadLookEnvironment(look);
  const double cpu = adaptingRadianceCpu(scene, look, &env.equirect);
  EXPECT_GT(gpu, 0.0);
  EXPECT_NEAR(cpu / gpu, 1.0, 0.02) << "cpu " << cpu << ", gpu " << gpu;
}
