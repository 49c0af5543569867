// What the performance work (issue 14, docs/PERFORMANCE.md) must not change: a prefiltered
// environment and generated textures read from the disk cache render bit for bit like
// freshly made ones; the editor's refined frame after interaction frames is the full
// render; shadow maps are reused only while what they show is unchanged (frames in steps:
// test_frame_steps.cpp; work off the UI thread: test_background_loading.cpp). No timings are asserted.
#include <gtest/gtest.h>

#include <cmath>
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>

#include "render/core/environment.h"
#include "render/core/interaction.h"
#include "render/core/framing.h"
#include "render/core/mesh_import.h"
#include "render/core/mesh_preview.h"
#include "render/core/preset.h"
#include "render/core/scene_parts.h"
#include "render/gl/pass_accumulate.h"
#include "render/gl/pass_timer.h"
#include "render/core/params.h"
#include "tests/gl_test.h"
#include "tests/gl/performance_util.h"

using namespace eyetooth;
namespace fs = std::filesystem;

using namespace eyetooth::perftest;

using PerformanceGl = test::GlTest;

TEST_F(PerformanceGl, CachedEnvironmentAndTexturesRenderBitIdentical) {
  TempCacheDir cache;
  const Look look = eyesLook();
  Renderer cold(shaders());
  const Image fresh = render(cold, look, 96, 64);
  ASSERT_TRUE(cold.environment().valid());
  EXPECT_FALSE(cold.environment().timing().fromCache);
  ASSERT_TRUE(fs::exists(cache.dir() + "/environments"));
  EXPECT_FALSE(fs::is_empty(cache.dir() + "/environments"));
  EXPECT_FALSE(fs::is_empty(cache.dir() + "/textures"));

  Renderer warm(shaders());
  const Image cached = render(warm, look, 96, 64);
  EXPECT_TRUE(warm.environment().timing().fromCache);
  EXPECT_TRUE(samePixels(fresh, cached)) << "a cached environment or texture changed the render";
}

TEST_F(PerformanceGl, DamagedEnvironmentCacheIsRecomputed) {
  TempCacheDir cache;
  Look look = eyesLook();
  look.setI(P::scene_model, 0);  // the sphere: only the environment matters here
  Renderer first(shaders());
  const Image fresh = render(first, look, 64, 64);
  for (const auto& e : fs::directory_iterator(cache.dir() + "/environments")) fs::resize_file(e.path(), 100);
  Renderer second(shaders());
  const Image again = render(second, look, 64, 64);
  EXPECT_FALSE(second.environment().timing().fromCache);  // the truncated entry was not used
  EXPECT_TRUE(samePixels(fresh, again));
}

TEST_F(PerformanceGl, RefinedFrameIsTheFullRender) {
  const Look look = eyesLook();
  Renderer reference(shaders());
  const Image full = render(reference, look, 96, 64);

  // The editor: interaction frames while the camera moves, then the refined frame at rest.
  Renderer editor(shaders());
  render(editor, look, 96, 64);
  const InteractionFrame f = InteractionScale().frame(96, 64);
  EXPECT_LT(f.width, 96);
  for (float dx : {5.0f, -3.0f}) {
    Look moving = interactionLook(look);
    moving.setV3(P::camera_position, look.v3(P::camera_position) + glm::vec3(dx, 0.0f, 0.0f));
    render(editor, moving, f.width, f.height);
  }
  const Image refined = render(editor, look, 96, 64);
  EXPECT_TRUE(samePixels(full, refined)) << "the refined frame differs from a full render of the same look";
}

namespace {

// How a quality switch changes the linear RGB of one frame: A, then B, then A again on one
// renderer (A's second frame must equal its first: no state left behind).
struct SwitchChange {
  size_t changed = 0, values = 0;  // RGB values that moved by more than 1e-4, of all
  double relative = 0.0;           // sum |A - B| / sum |A|
};
SwitchChange switchBackAndForth(Renderer& r, const Look& a, const Look& b) {
  const Image first = render(r, a, 96, 64), other = render(r, b, 96, 64), again = render(r, a, 96, 64);
  EXPECT_TRUE(samePixels(first, again)) << "switching back did not give the first frame again";
  SwitchChange c;
  double sum = 0.0, sumA = 0.0;
  for (size_t i = 0; i + 3 < first.pixels.size() && first.pixels.size() == other.pixels.size(); i += 4)
    for (int k = 0; k < 3; ++k) {
      const double d = std::abs(double(first.pixels[i + k]) - double(other.pixels[i + k]));
      c.changed += d > 1e-4;
      ++c.values;
      sum += d;
      sumA += std::abs(double(first.pixels[i + k]));
    }
  c.relative = sum / std::max(sumA, 1e-12);
  return c;
}

}  // namespace

// shading.texture_anisotropy reaches every material texture each frame, both ways: the eyes'
// generated textures seen at grazing angles (the eyeball's edge) filter differently.
TEST_F(PerformanceGl, TextureAnisotropyFollowsTheLook) {
  Look trilinear = eyesLook();
  trilinear.setI(P::shading_texture_anisotropy, 1);
  Look anisotropic = trilinear;
  anisotropic.setI(P::shading_texture_anisotropy, 16);
  Renderer r(shaders());
  EXPECT_GT(switchBackAndForth(r, trilinear, anisotropic).changed, 0u) << "anisotropic filtering changed no pixel";
}

// The iris filters its polar maps with shading.texture_anisotropy probes of its own (eye.frag,
// textureAniso; the hardware's anisotropy is off for those maps): the iris's pixels, away from
// the limbus where the sclera's map (hardware-filtered) joins in, change with the count.
TEST_F(PerformanceGl, IrisProbesFollowTheTextureAnisotropy) {
  Look look = eyesLook();
  look.setI(P::eye_texture_size, 1024);  // minified: the footprint covers many texels
  look.setI(P::shading_texture_anisotropy, 1);
  look.setF(P::scene_rotation_y, 35.0f);  // foreshortened irises
  look.setV3(P::camera_position, glm::vec3(0.0f, 5.2f, 200.0f));  // closer: the eyes fill the frame
  Look hit = look;
  hit.setI(P::shading_debug_view, 4);  // iris_hit: the refracted iris-plane point (mm), z = 1 on the cornea
  Renderer r(shaders());
  const Image where = render(r, hit, 192, 128);
  const Image one = render(r, look, 192, 128);
  Look probes = look;
  probes.setI(P::shading_texture_anisotropy, 8);
  const Image eight = render(r, probes, 192, 128);
  const float inner = 0.7f * look.f(P::eye_limbus_radius);  // mm: the sclera's map does not reach here
  size_t irisPixels = 0, changed = 0;
  for (size_t i = 0; i + 3 < where.pixels.size(); i += 4) {
    if (std::abs(where.pixels[i + 2] - 1.0f) > 1e-3f) continue;
    if (std::hypot(where.pixels[i], where.pixels[i + 1]) > inner) continue;
    ++irisPixels;
    float d = 0.0f;
    for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(one.pixels[i + k] - eight.pixels[i + k]));
    changed += d > 1e-4f;
  }
  std::printf("iris probes: %zu of %zu inner iris pixels changed from 1 to 8\n", changed, irisPixels);
  ASSERT_GT(irisPixels, 50u) << "the view shows too little iris to test";
  // Measured 136 of 149 with the probes, 10 of 149 with them compiled out (the sclera's hardware-filtered map
  // at the lower lid's edge): a quarter separates the two with room for other CPUs.
  EXPECT_GT(changed, irisPixels / 4) << "the iris's own anisotropic probes changed too few of its pixels";
}

// shadow.quality = fast (the interaction frame's) takes fewer taps of the same PCSS: it changes
// pixels only where the filter sees a penumbra, a little, and the full quality comes back.
TEST_F(PerformanceGl, FastShadowsChangeOnlyPenumbrae) {
  Look full = eyesLook();
  full.setI(P::scene_model, 4);  // the head: the lids and the nose cast penumbrae
  full.setI(P::shadow_resolution, 512);
  Look fast = full;
  fast.setI(P::shadow_quality, 1);
  Renderer r(shaders());
  const SwitchChange c = switchBackAndForth(r, full, fast);
  std::printf("fast shadows: %zu of %zu values changed, mean |change| / mean value %.4f\n", c.changed, c.values,
              c.relative);
  EXPECT_GT(c.changed, 0u) << "fast shadows changed nothing: the variant was not used";
  // Measured 0.002 (6 % of the values move); 0.02 leaves 10x for other CPUs' rasterization
  // while still failing if fast shadows darkened or lit whole surfaces.
  EXPECT_LT(c.relative, 0.02) << "fast shadows changed more than penumbrae";
}

// The interaction frame filters skin's shadows per pixel (shadow.skin_resolution = full): no
// mask pass, the same shadows as the mask gives them but for the upsample's error.
TEST_F(PerformanceGl, InteractionFramesFilterSkinShadowsPerPixel) {
  Look look = eyesLook();
  look.setI(P::scene_model, 4);  // the head: skin under the lids' and the nose's shadows
  look.setI(P::shadow_resolution, 512);
  const Look moving = interactionLook(look);
  Look masked = moving;
  masked.setI(P::shadow_skin_resolution, 1);  // half: the mask, as at rest
  Renderer r(shaders());
  PassTimer timer(PassTimer::Mode::FinishAndClock);
  RenderOptions o;
  o.timer = &timer;
  r.setOptions(o);
  auto drewMask = [&](const Look& l) {
    render(r, l, 96, 64);
    const auto passes = timer.results();
    return std::any_of(passes.begin(), passes.end(), [](const auto& p) { return p.first == "shadow_mask"; });
  };
  EXPECT_TRUE(drewMask(masked));
  EXPECT_FALSE(drewMask(moving)) << "the interaction frame drew skin's shadow mask";
  r.setOptions({});
  const SwitchChange c = switchBackAndForth(r, moving, masked);
  std::printf("skin shadows per pixel against the mask: %zu of %zu values changed, relative %.4f\n", c.changed,
              c.values, c.relative);
  EXPECT_GT(c.changed, 0u) << "per pixel and from the mask gave the same pixels: the switch did nothing";
  // Like fast shadows (above): the upsample moves a few edge pixels, a different source of
  // shadows (lit or black skin) would move the whole surface.
  EXPECT_LT(c.relative, 0.02);
}

TEST_F(PerformanceGl, ShadowMapsAreRedrawnOnlyWhenWhatTheyShowChanges) {
  Look look = eyesLook();
  Renderer r(shaders());
  render(r, look, 64, 48);
  const int first = r.shadowRedraws();
  EXPECT_EQ(first, 1);

  Look camera = look;  // a camera move and a material edit reuse the maps
  camera.setV3(P::camera_position, look.v3(P::camera_position) + glm::vec3(4.0f, 2.0f, 0.0f));
  camera.setF(P::ao_radius, 2.0f);
  const Image reused = render(r, camera, 64, 48);
  EXPECT_EQ(r.shadowRedraws(), first);
  r.invalidateShadows();
  const Image redrawn = render(r, camera, 64, 48);
  EXPECT_EQ(r.shadowRedraws(), first + 1);
  EXPECT_TRUE(samePixels(reused, redrawn)) << "reused shadow maps differ from redrawn ones";

  Look light = camera;  // a light move redraws them
  light.setV3(P::light0_position, look.v3(P::light0_position) + glm::vec3(10.0f, 0.0f, 0.0f));
  render(r, light, 64, 48);
  EXPECT_EQ(r.shadowRedraws(), first + 2);
  light.setI(P::shadow_resolution, 512);  // and so does their resolution
  render(r, light, 64, 48);
  EXPECT_EQ(r.shadowRedraws(), first + 3);

  // The interaction frame's look (fast shadow filter, no anisotropy) and the receivers' settings
  // (bias, normal offset, skin's mask resolution) filter the same maps: a drag's first frame and
  // the return to rest reuse them.
  render(r, interactionLook(light), 64, 48);
  Look receivers = light;
  receivers.setF(P::shadow_bias, 2.0f * light.f(P::shadow_bias) + 0.01f);
  receivers.setF(P::shadow_normal_offset, 2.0f * light.f(P::shadow_normal_offset) + 0.01f);
  render(r, receivers, 64, 48);
  render(r, light, 64, 48);
  EXPECT_EQ(r.shadowRedraws(), first + 3);
  Look lashes = light;  // what the lash strands cast does redraw them
  lashes.setF(P::eyelashes_density, 0.5f * light.f(P::eyelashes_density));
  render(r, lashes, 64, 48);
  EXPECT_EQ(r.shadowRedraws(), first + 4);
  lashes.setF(P::shadow_eyelash_opacity, 0.5f * light.f(P::shadow_eyelash_opacity));
  render(r, lashes, 64, 48);
  EXPECT_EQ(r.shadowRedraws(), first + 5);
}

// The viewport's antialiasing at rest: frames jittered by a sub-pixel offset
// (Renderer::beginFrame's jitterPx, Camera::jitterNdc) averaged by AccumulatePass.
TEST_F(PerformanceGl, JitteredFramesMoveTheImageAndAccumulateToTheirMean) {
  // The offsets: none for the first sample, then spread over the pixel.
  EXPECT_EQ(accumulationJitter(0), glm::vec2(0.0f));
  for (int k = 1; k < 16; ++k) {
    const glm::vec2 j = accumulationJitter(k);
    EXPECT_GE(j.x, -0.5f);
    EXPECT_LT(j.x, 0.5f);
    EXPECT_GE(j.y, -0.5f);
    EXPECT_LT(j.y, 0.5f);
    for (int m = 0; m < k; ++m) EXPECT_NE(accumulationJitter(m), j) << k << " repeats " << m;
  }
  // A jitter of one whole pixel is the image moved by one pixel (no shadows and no AO, whose
  // noise follows the screen: the rest moves with the geometry).
  Look look = eyesLook();
  look.setI(P::shadow_enabled, 0);
  look.setI(P::ao_enabled, 0);
  const int w = 64, h = 48;
  Renderer r(shaders());
  r.updatePupil(look, -1.0);
  const Image still = render(r, look, w, h);
  r.beginFrame(look, w, h, 1, glm::vec2(1.0f, 0.0f));
  EXPECT_TRUE(r.framePendingFor(look, w, h, glm::vec2(1.0f, 0.0f)));
  EXPECT_FALSE(r.framePendingFor(look, w, h)) << "a jittered frame is not the plain one";
  while (!r.stepFrame()) {
  }
  const Image moved = r.readLinear(look);
  double right = 0.0, none = 0.0, left = 0.0;  // mean |difference| against the still moved so
  for (int y = 0; y < h; ++y)
    for (int x = 1; x + 1 < w; ++x)
      for (int c = 0; c < 3; ++c) {
        right += std::abs(moved.at(x, y)[c] - still.at(x - 1, y)[c]);
        none += std::abs(moved.at(x, y)[c] - still.at(x, y)[c]);
        left += std::abs(moved.at(x, y)[c] - still.at(x + 1, y)[c]);
      }
  std::printf("1 px jitter: |moved - still| moved right %.5f, not moved %.5f, moved left %.5f (sums)\n", right, none,
              left);
  // Measured 0.0008 / 0.0042 per value (the rest: the eyes' lashes and overlays are not exactly
  // shift-invariant at 64x48); 3x leaves room for other rasterizers.
  EXPECT_LT(right * 3.0, none) << "a 1 px jitter is not a 1 px move to the right";
  EXPECT_LT(right * 3.0, left);
  // The mean: sample 0 replaces, sample n weighs 1 / (n + 1).
  auto constant = [](float v) {
    Texture2D t(GL_RGBA8, 4, 4);
    std::vector<unsigned char> px(4 * 4 * 4, (unsigned char)std::lround(v * 255.0f));
    glTextureSubImage2D(t.id(), 0, 0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    return t;
  };
  const Texture2D a = constant(0.2f), b = constant(0.6f), c = constant(1.0f);
  AccumulatePass acc;
  auto meanAt = [&acc] {
    float px[4];
    glGetTextureSubImage(acc.mean().id(), 0, 1, 1, 0, 1, 1, 1, GL_RGBA, GL_FLOAT, sizeof px, px);
    return px[0];
  };
  acc.add(shaders(), b, 5);  // a new size starts at 0 whatever the count
  EXPECT_NEAR(meanAt(), 0.6f, 2e-3f);
  acc.add(shaders(), a, 0);
  EXPECT_NEAR(meanAt(), 0.2f, 2e-3f);
  acc.add(shaders(), b, 1);
  EXPECT_NEAR(meanAt(), 0.4f, 2e-3f);
  acc.add(shaders(), c, 2);
  EXPECT_NEAR(meanAt(), 0.6f, 2e-3f);
}
