// Work the editor does off the UI thread (issue 14): a new environment loaded on a worker and
// prefiltered in steps, generated and file textures read and prepared on workers. Meanwhile
// frames show what was there before; once done, the same pixels as inline. No timings are asserted.
#include <gtest/gtest.h>

#include <cmath>
#include <stdlib.h>
#include <unistd.h>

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
#include "render/core/params.h"
#include "tests/gl_test.h"

#include "tests/gl/performance_util.h"

using namespace eyetooth;
using namespace eyetooth::perftest;
namespace fs = std::filesystem;

using PerformanceGl = test::GlTest;

// The sphere under the studio and under the sky (the environment is all that differs), each
// rendered whole by `r`: what the stepped environment tests compare against.
namespace {
struct TwoMaps {
  Look studio, sky;
  Image studioWhole, skyWhole;
};
TwoMaps twoMaps(Renderer& r) {
  TwoMaps m;
  m.studio.setI(P::scene_model, 0);
  m.studio.setI(P::shadow_enabled, 0);
  m.sky = m.studio;
  m.sky.setI(P::env_builtin, 1);
  m.studioWhole = render(r, m.studio, 64, 48);
  m.skyWhole = render(r, m.sky, 64, 48);
  EXPECT_FALSE(samePixels(m.studioWhole, m.skyWhole));
  return m;
}
}  // namespace

// The editor's environment prefilter in steps (EnvironmentGpu::setStepBudgetMs): while a new
// map is prefiltered, frames show the previous environment; a newer request replaces a pending
// one, whose result is never shown; once done, the frame is the one a whole prefilter gives.
TEST_F(PerformanceGl, SteppedEnvironmentPrefilterShowsTheOldMapUntilDone) {
  TempCacheDir cache;  // computed, not read from the disk cache (which loads in one step)
  Renderer whole(shaders());
  const TwoMaps maps = twoMaps(whole);
  const Look &studio = maps.studio, &sky = maps.sky;
  const Image &studioWhole = maps.studioWhole, &skyWhole = maps.skyWhole;

  TempCacheDir fresh;  // the stepped renderer computes both maps too
  Renderer stepped(shaders());
  stepped.environment().setStepBudgetMs(1e-6);  // one step per call
  EXPECT_TRUE(samePixels(render(stepped, studio, 64, 48), studioWhole)) << "the first map is made whole";
  EXPECT_FALSE(stepped.environment().pending());
  EXPECT_TRUE(samePixels(render(stepped, sky, 64, 48), studioWhole)) << "a pending map was shown";
  EXPECT_TRUE(stepped.environment().pending());
  EXPECT_TRUE(samePixels(render(stepped, studio, 64, 48), studioWhole));  // back: the sky's job is dropped
  EXPECT_FALSE(stepped.environment().pending());
  render(stepped, sky, 64, 48);
  const unsigned shown = stepped.environment().generation();  // the viewport renders again when it moves
  for (int i = 0; stepped.environment().loading(); ++i) {  // the map is made on the worker
    ASSERT_LT(i, 20000) << "the worker never finished loading the sky";
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  int steps = 1;
  while (stepped.environment().pending()) {
    const bool finished = stepped.environment().advance();
    ++steps;
    EXPECT_EQ(finished, !stepped.environment().pending());
    ASSERT_LT(steps, 1000);
  }
  EXPECT_GT(steps, 10) << "the prefilter did not run in steps";
  EXPECT_EQ(stepped.environment().generation(), shown + 1) << "finishing did not count a new environment";
  EXPECT_TRUE(samePixels(render(stepped, sky, 64, 48), skyWhole)) << "a stepped prefilter differs from a whole one";
  EXPECT_EQ(stepped.environment().sourceName(), whole.environment().sourceName());

  TempCacheDir third;  // finish(): what a screenshot does with a pending map
  Renderer shot(shaders());
  shot.environment().setStepBudgetMs(1e-6);
  render(shot, studio, 64, 48);
  render(shot, sky, 64, 48);
  ASSERT_TRUE(shot.environment().pending());
  EXPECT_TRUE(shot.environment().finish());
  EXPECT_FALSE(shot.environment().pending());
  EXPECT_TRUE(samePixels(render(shot, sky, 64, 48), skyWhole));
}

// The load of a new map (an EXR's decode: ~200 ms) runs on a worker in the editor: while the
// loader is held back, update() and advance() return and frames show the previous map; a
// failed load reports its error and keeps the map; finish() waits for the load. The loader is
// replaced by one that waits for the test's signal, so the order is forced, not timed.
TEST_F(PerformanceGl, SteppedEnvironmentLoadsOnAWorkerWhileFramesGoOn) {
  TempCacheDir cache;
  Renderer whole(shaders());
  const TwoMaps maps = twoMaps(whole);
  const Look &studio = maps.studio, &sky = maps.sky;
  const Image &studioWhole = maps.studioWhole, &skyWhole = maps.skyWhole;

  Renderer stepped(shaders());
  EnvironmentGpu& env = stepped.environment();
  env.setStepBudgetMs(1e-6);
  std::mutex mu;
  std::condition_variable cv;
  bool release = false;
  std::atomic<int> loads{0};
  env.setMapLoader([&](const Look& l) {
    ++loads;
    std::unique_lock<std::mutex> lock(mu);
    // The sky waits for the test (10 s at most: a load on the calling thread fails the checks below, not hangs).
    if (l.i(P::env_builtin) == 1) cv.wait_for(lock, std::chrono::seconds(10), [&] { return release; });
    return loadLookEnvironment(l);
  });
  ASSERT_TRUE(samePixels(render(stepped, studio, 64, 48), studioWhole));  // the first map: inline
  EXPECT_TRUE(samePixels(render(stepped, sky, 64, 48), studioWhole)) << "update() waited for the held-back load";
  EXPECT_TRUE(env.loading());
  EXPECT_TRUE(env.pending());
  EXPECT_FALSE(env.advance()) << "advance() finished a map still loading";
  EXPECT_TRUE(samePixels(render(stepped, sky, 64, 48), studioWhole));
  // The worker may not have reached the loader yet (seen once on a loaded machine): at most the
  // studio's and the sky's loads so far, exactly those once the load is done.
  EXPECT_LE(loads.load(), 2) << "the same request was loaded twice";
  {
    std::lock_guard<std::mutex> lock(mu);
    release = true;
  }
  cv.notify_all();
  EXPECT_TRUE(env.finish()) << "finish() had nothing pending";
  EXPECT_FALSE(env.pending());
  EXPECT_EQ(loads.load(), 2) << "the sky was not loaded exactly once";
  EXPECT_TRUE(samePixels(render(stepped, sky, 64, 48), skyWhole)) << "the map loaded on the worker differs";

  // A load that fails on the worker: the error names it, the sky stays up.
  env.setMapLoader([](const Look&) -> EnvironmentMap { throw std::runtime_error("'missing.exr': cannot open"); });
  Look broken = sky;
  broken[P::env_path].path = "missing.exr";
  render(stepped, broken, 64, 48);
  env.finish();
  EXPECT_FALSE(env.pending());
  EXPECT_EQ(env.error(), "'missing.exr': cannot open");
  EXPECT_TRUE(samePixels(render(stepped, broken, 64, 48), skyWhole)) << "a failed load replaced the map shown";
}

TEST_F(PerformanceGl, SupersededBackgroundTextureNeverShows) {
  TempCacheDir cache;  // nothing cached: every iris is generated
  Look brown = eyesLook(), blue = brown, green = brown;
  blue.setI(P::iris_color, 1);
  green.setI(P::iris_color, 2);
  Renderer reference(shaders());
  const Image blueImage = render(reference, blue, 64, 48);
  const Image greenImage = render(reference, green, 64, 48);
  ASSERT_FALSE(samePixels(blueImage, greenImage));

  Renderer editor(shaders());
  useBackgroundTextures(editor);
  const Image brownImage = render(editor, brown, 64, 48);  // the first texture: waited for
  render(editor, blue, 64, 48);    // starts blue in the background; brown stays up
  render(editor, green, 64, 48);   // supersedes blue before it can show
  int frames = 0;
  while (editor.texturesPending() || editor.texturesReady()) {
    const Image now = render(editor, green, 64, 48);
    EXPECT_FALSE(samePixels(now, blueImage)) << "the superseded (blue) texture was shown";
    ASSERT_LT(++frames, 100000);
  }
  const Image done = render(editor, green, 64, 48);
  EXPECT_TRUE(samePixels(done, greenImage));
  EXPECT_FALSE(samePixels(done, brownImage));
}

// A generated texture that finishes while a frame is in steps waits for the next frame's first
// step (SceneAssets::build(look, takeTextures)): the frame in flight completes in its steps with
// the texture it began with, neither restarted nor lengthened by the upload, and neither the
// parts query nor the pupil's between steps take it; the next frame shows the new texture.
TEST_F(PerformanceGl, AFinishedTextureWaitsForTheNextFramesFirstStep) {
  TempCacheDir cache;  // nothing cached: the blue iris is generated
  Look brown = eyesLook(), blue = brown;
  blue.setI(P::iris_color, 1);
  Renderer reference(shaders());
  const Image blueImage = render(reference, blue, 64, 48);

  Renderer editor(shaders());
  useBackgroundTextures(editor);
  const Image brownImage = render(editor, brown, 64, 48);  // the first texture: waited for
  ASSERT_FALSE(samePixels(brownImage, blueImage));
  editor.updatePupil(blue, -1.0);
  editor.beginFrame(blue, 64, 48, 3);
  EXPECT_FALSE(editor.stepFrame());  // the first step asks for blue in the background
  for (int i = 0; !editor.texturesReady(); ++i) {
    // Ready may come between the two reads (a slow run, the sanitizers'): then it is not pending.
    ASSERT_TRUE(editor.texturesPending() || editor.texturesReady()) << "the blue iris was never asked for";
    ASSERT_LT(i, 60000) << "the blue iris never finished";
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  editor.sceneParts(blue);            // what the editor asks between steps
  editor.adaptingRadiance(blue);
  int steps = 2;  // the first step above, and the one that completes the frame
  while (!editor.stepFrame()) ++steps;
  EXPECT_EQ(steps, Renderer::frameSteps(3)) << "the frame began again for the texture";
  EXPECT_TRUE(samePixels(editor.readLinear(blue), brownImage)) << "the texture was taken after the first step";
  EXPECT_TRUE(editor.texturesReady()) << "something took the texture between steps";
  EXPECT_TRUE(samePixels(render(editor, blue, 64, 48), blueImage)) << "the next frame did not show it";
  EXPECT_FALSE(editor.texturesReady());
}

// The parts' texture files (the head's baked maps) are read and prepared on a worker in the
// editor (RenderOptions::backgroundTextures): while the loader is held back prepareScene()
// returns at once and says the scene is incomplete, without asking again; once the files are
// read it is complete (their uploads spread over calls by a time budget, at least one a call) and
// the frame is the one an inline renderer makes (the same texels: the prepared levels are the
// inline upload's). A render() of an incomplete scene waits for its
// textures instead of drawing without them. The loader waits for the test's signal, so the order
// is forced, not timed.
TEST_F(PerformanceGl, PartTexturesAreReadOnAWorkerAndRenderAsInline) {
  TempCacheDir cache;
  Look look = eyesLook();
  look.setI(P::scene_model, 4);  // the head: its baked hybrid normal and colour maps
  Renderer inlineRenderer(shaders());
  const Image reference = render(inlineRenderer, look, 64, 48);

  // Before the renderer: its workers, which call the loader, are joined when it goes.
  std::mutex mu;
  std::condition_variable cv;
  bool release = false;
  std::atomic<int> loads{0};
  Renderer editor(shaders());
  useBackgroundTextures(editor);
  editor.setTextureLoader([&](const TextureRef& ref, std::string& warning) {
    {
      std::unique_lock<std::mutex> lock(mu);
      // 10 s at most: a load on the calling thread fails the checks below, not hangs.
      cv.wait_for(lock, std::chrono::seconds(10), [&] { return release; });
    }
    ++loads;
    return loadTextureOrChecker(ref, warning);
  });
  EXPECT_FALSE(editor.prepareScene(look)) << "the scene was complete with its texture files held back";
  EXPECT_TRUE(editor.partTexturesPending());
  EXPECT_FALSE(editor.prepareScene(look));
  EXPECT_EQ(loads.load(), 0) << "prepareScene() read a texture on the calling thread";
  {
    std::lock_guard<std::mutex> lock(mu);
    release = true;
  }
  cv.notify_all();
  for (int i = 0; editor.partTexturesPending(); ++i) {
    ASSERT_LT(i, 60000) << "the texture files were never read";
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  // Their uploads with no time to spare: one a call, the scene complete with the last.
  int partial = 0;
  while (!editor.prepareScene(look, 1e-9)) ASSERT_LT(++partial, 100000);
  EXPECT_GE(loads.load(), 8) << "the head's maps";
  EXPECT_GE(partial, loads.load() - 1) << "the uploads were not spread over the calls";
  const int read = loads.load();
  EXPECT_TRUE(samePixels(render(editor, look, 64, 48), reference)) << "the background-read textures differ";
  EXPECT_TRUE(editor.prepareScene(look));
  EXPECT_EQ(loads.load(), read) << "a texture was read twice";

  // render() waits for the files of a scene that has none of them yet.
  Renderer waiting(shaders());
  useBackgroundTextures(waiting);
  EXPECT_TRUE(samePixels(render(waiting, look, 64, 48), reference)) << "a frame was drawn without its textures";
}

// A part's texture that cannot be made on the worker (the loader throws: out of memory, a broken
// decoder) stands in as a checker with a warning, as a missing file does; the other textures of
// the set still arrive and the scene completes (a failed job is never asked for again, so an
// all-or-nothing set would have broken the scene for good).
TEST_F(PerformanceGl, AnUnreadablePartTextureIsACheckerNotABrokenScene) {
  TempCacheDir cache;
  Look look = eyesLook();
  look.setI(P::scene_model, 4);
  std::atomic<int> calls{0};
  Renderer editor(shaders());
  useBackgroundTextures(editor);
  editor.setTextureLoader([&](const TextureRef& ref, std::string& warning) {
    if (calls++ == 0) throw std::runtime_error("the decoder gave up");
    return loadTextureOrChecker(ref, warning);
  });
  int polls = 0;
  while (!editor.prepareScene(look)) {
    ASSERT_LT(++polls, 60000) << "the texture files were never read";
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_GE(calls.load(), 8);
  int named = 0;
  for (const std::string& w : editor.sceneWarnings()) named += w.find("the decoder gave up; using a checker") != std::string::npos;
  EXPECT_EQ(named, 1) << "the failed texture's warning";
  EXPECT_NO_THROW(render(editor, look, 64, 48));
}
