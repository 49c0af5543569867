// The editor's frames in steps (issue 14: no UI frame longer than ~100 ms on a CPU rasterizer):
// shadow maps, skin's shadow mask and storage of a new size over several calls, the surface pass
// in bands cut by measured cost, and a big mesh's preview triangles for interaction frames; each
// bit for bit the frame drawn in one call. No timings are asserted.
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
#include "render/core/params.h"
#include "shaders/common_constants.h"
#include "tests/gl_test.h"

#include "tests/gl/performance_util.h"

using namespace eyetooth;
using namespace eyetooth::perftest;
namespace fs = std::filesystem;

using PerformanceGl = test::GlTest;

// The shadow maps redrawn in steps of a triangle budget (RenderOptions::shadowTrianglesPerStep,
// the editor's, so that a big mesh's maps never hold a UI frame long): the frame's first step
// repeats until the maps are done, and the frame is bit for bit the one drawn in one call; an
// edit between two of those steps starts the maps over, still right.
TEST_F(PerformanceGl, ShadowMapsInStepsAreTheMapsOfOneCall) {
  Look look = eyesLook();
  look.setI(P::scene_model, 4);  // the head (~28k triangles and the lashes) into two maps
  look.setI(P::shadow_resolution, 512);
  Renderer whole(shaders());
  const Image expected = render(whole, look, 96, 64);

  Renderer stepped(shaders());
  RenderOptions o;
  o.shadowTrianglesPerStep = 5000;
  stepped.setOptions(o);
  stepped.updatePupil(look, -1.0);
  Look other = look;
  other.setF(P::scene_rotation_y, 25.0f);  // other maps
  stepped.beginFrame(other, 96, 64, 2);
  EXPECT_FALSE(stepped.stepFrame());  // its maps half drawn, then dropped for `look`
  stepped.beginFrame(look, 96, 64, 2);
  int steps = 1;
  while (!stepped.stepFrame()) ++steps;
  EXPECT_GT(steps, Renderer::frameSteps(2) + 5) << "the maps were drawn in one step";
  EXPECT_TRUE(samePixels(expected, stepped.readLinear(look))) << "the maps drawn in steps differ";
  // The same through render(), which runs every step.
  stepped.render(other, 96, 64);
  stepped.render(look, 96, 64);
  EXPECT_TRUE(samePixels(expected, stepped.readLinear(look)));
}

// Skin's shadow mask (shadow.skin_resolution = half) drawn in steps of the same budget: the
// frame's second step repeats, about once per 5000 of the head's skin triangles more than
// without a mask, and the frame is bit for bit the one drawn in one call.
TEST_F(PerformanceGl, SkinsShadowMaskInStepsIsTheMaskOfOneCall) {
  Look look = eyesLook();
  look.setI(P::scene_model, 4);
  look.setI(P::shadow_resolution, 512);
  RenderOptions o;
  o.shadowTrianglesPerStep = 5000;
  auto steppedFrame = [&](const Look& l, int& steps) {
    Renderer r(shaders());
    r.setOptions(o);
    r.updatePupil(l, -1.0);
    r.beginFrame(l, 96, 64, 2);
    steps = 1;
    while (!r.stepFrame()) ++steps;
    return r.readLinear(l);
  };
  Look full = look;
  full.setI(P::shadow_skin_resolution, 0);
  int withMask = 0, without = 0;
  steppedFrame(full, without);
  Renderer whole(shaders());
  const Image expected = render(whole, look, 96, 64);
  EXPECT_TRUE(samePixels(expected, steppedFrame(look, withMask))) << "the mask drawn in steps differs";
  EXPECT_GE(withMask - without, 4) << "the mask was not drawn in steps: " << withMask << " vs " << without;
}

// A surface band's parts drawn over several calls (RenderOptions::surfaceMsPerStep, the
// editor's: llvmpipe compiles a program's draw-time variant inside its first draw, and the
// startup's first frame drew every material in one 80 ms step). With no time to spare every
// call draws one part and the band's step repeats; the frame is bit for bit the one drawn in
// one call, its overlays (blended over the eyes after the opaque parts) included, also after a
// new frame begun half-way through a band; timed by advanceFrame, a band's calls count together.
TEST_F(PerformanceGl, SurfaceBandsDrawnInCallsAreTheWholeFrame) {
  Look look = eyesLook();
  look.setI(P::scene_model, 4);  // the head: skin, teeth, eyes, lashes, occlusion and tear film
  look.setI(P::shadow_resolution, 512);
  Renderer whole(shaders());
  const Image expected = render(whole, look, 96, 64);
  const Image expectedNormals = whole.readAov(Aov::Normal, look);

  RenderOptions o;
  o.surfaceMsPerStep = 1e-9;
  Renderer stepped(shaders());
  stepped.setOptions(o);
  stepped.updatePupil(look, -1.0);
  // Half-way through the first band, the frame begun again (a new edit, then back).
  Look other = look;
  other.setF(P::scene_rotation_y, 25.0f);
  stepped.beginFrame(other, 96, 64, 2);
  for (int i = 0; i < Renderer::kFirstBandStep + 2; ++i) EXPECT_FALSE(stepped.stepFrame());
  stepped.beginFrame(look, 96, 64, 2);
  int steps = 1;
  while (!stepped.stepFrame()) ++steps;
  // Each band a call per part drawn: the head's look draws at least 8 parts.
  EXPECT_GE(steps, Renderer::frameSteps(2) + 2 * 7) << "the bands' parts were not drawn in calls";
  EXPECT_TRUE(samePixels(expected, stepped.readLinear(look))) << "the bands drawn in calls differ";
  EXPECT_TRUE(samePixels(expectedNormals, stepped.readAov(Aov::Normal, look)));
  // And through render(), which runs every step and call.
  stepped.render(look, 96, 64);
  EXPECT_TRUE(samePixels(expected, stepped.readLinear(look)));

  // Timed by advanceFrame, each band's calls count together: the steps' times add up to the
  // frame's, and the bands' measurement is their steps' (the next frame's cut and pace).
  Renderer timed(shaders());
  timed.setOptions(o);
  timed.updatePupil(look, -1.0);
  timed.beginFrame(look, 96, 64, 2);
  while (!timed.advanceFrame(1e9)) {
  }
  double sum = 0.0;
  for (double ms : timed.stepTimesMs()) sum += ms;
  EXPECT_EQ(timed.stepTimesMs().size(), size_t(Renderer::frameSteps(2)));
  // The same times added in another order: equal but for rounding (one call's time is ~1e-3 ms).
  EXPECT_NEAR(sum, timed.steppedFrameMs(), 1e-9 * timed.steppedFrameMs()) << "a band's calls were not summed";
  EXPECT_TRUE(samePixels(expected, timed.readLinear(look)));

  // Without the option a band is one call.
  Renderer once(shaders());
  once.updatePupil(look, -1.0);
  once.beginFrame(look, 96, 64, 2);
  steps = 1;
  while (!once.stepFrame()) ++steps;
  EXPECT_EQ(steps, Renderer::frameSteps(2));
}

// A frame begun again from its first step half-way through a band drawn in calls (a new
// environment finished meanwhile: Renderer::stepFrame's restart) draws that band again from its
// first part, cleared: the frame is the whole one of the new environment.
TEST_F(PerformanceGl, ABandInCallsStartsOverWithItsFrame) {
  TempCacheDir cache;
  Look studio = eyesLook();
  studio.setI(P::scene_model, 4);
  studio.setI(P::shadow_resolution, 512);
  Look sky = studio;
  sky.setI(P::env_builtin, 1);
  Renderer whole(shaders());
  const Image skyWhole = render(whole, sky, 96, 64);

  TempCacheDir fresh;  // the sky computed in steps, not read from the disk cache in one
  Renderer stepped(shaders());
  RenderOptions o;
  o.surfaceMsPerStep = 1e-9;
  stepped.setOptions(o);
  stepped.environment().setStepBudgetMs(1e-6);
  render(stepped, studio, 96, 64);
  stepped.updatePupil(sky, -1.0);
  stepped.beginFrame(sky, 96, 64, 2);  // begun with the studio's maps: the sky's are pending
  for (int i = 0; i < Renderer::kFirstBandStep + 2; ++i) ASSERT_FALSE(stepped.stepFrame());
  ASSERT_TRUE(stepped.environment().pending());
  for (int i = 0; stepped.environment().loading(); ++i) {
    ASSERT_LT(i, 20000) << "the worker never finished loading the sky";
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_TRUE(stepped.environment().finish());
  stepped.updatePupil(sky, -1.0);  // settled under the sky, as the whole frame's (the restart takes it)
  int steps = 0;
  while (!stepped.stepFrame()) ++steps;
  EXPECT_GE(steps, Renderer::frameSteps(2) + 2) << "the frame was not begun again";
  EXPECT_TRUE(samePixels(skyWhole, stepped.readLinear(sky))) << "the band begun again kept its old parts";
}

// The editor's refined frame in steps (Renderer::beginFrame/stepFrame): the surface pass in
// scissored bands, then the screen-space passes. Bit for bit the frame render() makes, in
// frameSteps(bands) steps; a frame dropped half-way (a new edit) leaves nothing behind.
TEST_F(PerformanceGl, AFrameInStepsIsTheWholeFrame) {
  Look look = eyesLook();
  look.setI(P::scene_model, 4);  // the head: every pass, overlays and the AO across band edges
  look.setI(P::shadow_resolution, 512);
  Renderer whole(shaders());
  const Image expected = render(whole, look, 96, 64);

  Renderer stepped(shaders());
  stepped.updatePupil(look, -1.0);
  Look other = look;
  other.setF(P::scene_rotation_y, 25.0f);  // every surface pixel differs
  stepped.beginFrame(other, 96, 64, 3);  // dropped after two steps by the next beginFrame
  EXPECT_FALSE(stepped.stepFrame());
  EXPECT_FALSE(stepped.stepFrame());
  for (int bands : {1, 5, 64}) {
    stepped.render(other, 96, 64);  // the targets hold another frame: every pixel must be redrawn
    stepped.beginFrame(look, 96, 64, bands);
    int steps = 1;
    while (!stepped.stepFrame()) {
      ASSERT_TRUE(stepped.framePending());
      ++steps;
    }
    EXPECT_FALSE(stepped.framePending());
    EXPECT_EQ(steps, Renderer::frameSteps(bands)) << bands << " bands";
    EXPECT_TRUE(samePixels(expected, stepped.readLinear(look))) << "the frame in " << bands << " bands differs";
  }
  // The editor's way: advanceFrame with no budget left runs one step a call (at least one).
  stepped.render(other, 96, 64);
  stepped.beginFrame(look, 96, 64, 4);
  EXPECT_TRUE(stepped.framePendingFor(look, 96, 64));
  EXPECT_FALSE(stepped.framePendingFor(other, 96, 64));
  EXPECT_FALSE(stepped.framePendingFor(look, 96, 48));
  int calls = 1;
  while (!stepped.advanceFrame(0.0)) ++calls;
  EXPECT_EQ(calls, Renderer::frameSteps(4));
  EXPECT_GT(stepped.steppedFrameMs(), 0.0);
  EXPECT_TRUE(samePixels(expected, stepped.readLinear(look))) << "the frame advanced step by step differs";
  // The next frame of this height cuts its bands by the cost advanceFrame measured
  // (equalCostBands): wherever the cuts fall, the frame is the same.
  stepped.render(other, 96, 64);
  stepped.beginFrame(look, 96, 64, 4);
  const std::vector<int> rows = stepped.pendingBandRows();
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows.front(), 0);
  EXPECT_EQ(rows.back(), 64);
  for (size_t i = 1; i < rows.size(); ++i) EXPECT_GT(rows[i], rows[i - 1]);
  while (!stepped.advanceFrame(0.0)) {
  }
  EXPECT_TRUE(samePixels(expected, stepped.readLinear(look))) << "the frame in bands of equal cost differs";
  // Another framing (here the head turned) has other costs per row: not this measurement. Equal
  // rows until its first step cuts them by where its parts project (below).
  EXPECT_TRUE(stepped.hasBandMeasurement(look, 64));
  EXPECT_FALSE(stepped.hasBandMeasurement(other, 64));
  EXPECT_FALSE(stepped.hasBandMeasurement(look, 48)) << "another height";
  stepped.beginFrame(other, 96, 64, 4);
  EXPECT_EQ(stepped.pendingBandRows(), (std::vector<int>{0, 16, 32, 48, 64}));
  stepped.render(look, 96, 64);
}

// A framing's first frame (nothing measured): its bands cut by the parts' projected bounds,
// weighted by their shaders' cost (render/core/band_prior.h), so the band through the eyes is
// narrower than equal rows would make it; the same pixels as a whole frame.
TEST_F(PerformanceGl, AFramingsFirstBandsAreNarrowOverTheEyes) {
  Look look = eyesLook();
  look.setI(P::scene_model, 4);  // the head, framed on the face: the eyes a few rows of it
  look.setI(P::shadow_resolution, 512);
  const int w = 96, h = 64, bands = 6;
  Renderer whole(shaders());
  const Image expected = render(whole, look, w, h);
  // GL rows (bottom up) holding eyeball pixels (sclera, iris, cornea): the image's rows top down.
  const Image material = whole.readAov(Aov::MaterialId, look);
  std::vector<int> eyePixels(size_t(h), 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int m = int(std::lround(material.pixels[(size_t(y) * size_t(w) + size_t(x)) * size_t(material.channels)]));
      if (m == ET_MATERIAL_SCLERA || m == ET_MATERIAL_IRIS || m == ET_MATERIAL_CORNEA) ++eyePixels[size_t(h - 1 - y)];
    }
  const int eyeRow = int(std::max_element(eyePixels.begin(), eyePixels.end()) - eyePixels.begin());
  ASSERT_GT(eyePixels[size_t(eyeRow)], 0) << "no eye in the frame";

  Renderer first(shaders());
  first.updatePupil(look, -1.0);
  first.beginFrame(look, w, h, bands);
  ASSERT_FALSE(first.hasBandMeasurement(look, h));
  EXPECT_FALSE(first.stepFrame());  // the scene and its shadow maps: the bands are cut here
  const std::vector<int> rows = first.pendingBandRows();
  ASSERT_EQ(rows.size(), size_t(bands) + 1);
  int eyeBand = -1;
  for (int b = 0; b < bands; ++b)
    if (rows[size_t(b)] <= eyeRow && eyeRow < rows[size_t(b) + 1]) eyeBand = b;
  ASSERT_GE(eyeBand, 0);
  const int eyeBandRows = rows[size_t(eyeBand) + 1] - rows[size_t(eyeBand)];
  EXPECT_LT(eyeBandRows, h / bands) << "the band through the eyes (row " << eyeRow << ") is as tall as equal rows";
  while (!first.advanceFrame(0.0)) {  // timed, as the editor's: the next frame is measured
  }
  EXPECT_TRUE(samePixels(expected, first.readLinear(look))) << "the frame in the prior's bands differs";
  // Its bands' times are the next frame's measurement, which its first step keeps (no prior).
  ASSERT_TRUE(first.hasBandMeasurement(look, h));
  first.beginFrame(look, w, h, bands);
  const std::vector<int> measured = first.pendingBandRows();
  EXPECT_FALSE(first.stepFrame());
  EXPECT_EQ(first.pendingBandRows(), measured) << "a measured frame's bands were cut by the prior";
  while (!first.stepFrame()) {
  }
}

// Storage of a new size allocated apart (RenderOptions::allocationMsPerStep, the editor's: a
// view's first frame at 1280×720 allocated ~105 ms of targets and maps in one UI frame): the
// first step repeats, a call per frame target with no time to spare and one for the shadow
// maps' storage before they are drawn, and the frame is bit for bit the whole one; a new size
// half-way allocates afresh, still right.
TEST_F(PerformanceGl, StorageOfANewSizeIsAllocatedInStepsApartFromTheDrawing) {
  Look look = eyesLook();
  look.setI(P::scene_model, 4);
  look.setI(P::shadow_resolution, 512);
  Renderer whole(shaders());
  const Image expected = render(whole, look, 96, 64);
  const Image expectedSmall = render(whole, look, 80, 48);

  RenderOptions o;
  o.allocationMsPerStep = 1e-9;  // one target a call
  auto stepsOf = [&](Renderer& r, int w, int h) {
    r.beginFrame(look, w, h, 2);
    int steps = 1;
    while (!r.stepFrame()) ++steps;
    return steps;
  };
  Renderer stepped(shaders());
  stepped.setOptions(o);
  stepped.updatePupil(look, -1.0);
  // 9 frame targets and the maps' storage, each a call of the first step: 10 more than the frame's.
  EXPECT_EQ(stepsOf(stepped, 96, 64), Renderer::frameSteps(2) + 10);
  EXPECT_TRUE(samePixels(expected, stepped.readLinear(look))) << "the frame after allocations in steps differs";
  EXPECT_EQ(stepped.targets().width, 96);
  EXPECT_EQ(stepsOf(stepped, 96, 64), Renderer::frameSteps(2)) << "the same size allocated again";

  // Half-way to another size, a third: its targets all allocated afresh.
  stepped.beginFrame(look, 64, 40, 2);
  for (int i = 0; i < 4; ++i) EXPECT_FALSE(stepped.stepFrame());
  EXPECT_EQ(stepped.targets().width, 0) << "a half-allocated set must not claim a size";
  EXPECT_EQ(stepsOf(stepped, 80, 48), Renderer::frameSteps(2) + 9);
  EXPECT_TRUE(samePixels(expectedSmall, stepped.readLinear(look)));
  // And a whole frame after a half-allocated set.
  stepped.beginFrame(look, 64, 40, 2);
  EXPECT_FALSE(stepped.stepFrame());
  stepped.setOptions(RenderOptions());
  stepped.render(look, 96, 64);
  EXPECT_TRUE(samePixels(expected, stepped.readLinear(look)));

  // Without the option, nothing repeats.
  Renderer once(shaders());
  once.updatePupil(look, -1.0);
  EXPECT_EQ(stepsOf(once, 96, 64), Renderer::frameSteps(2));
}

// The A/B views' B takes A's step and band times for its first frame (Renderer::adoptStepTimes):
// its bands are cut by A's measured costs, as A's next frame's would be, not in equal rows.
TEST_F(PerformanceGl, AdoptedStepTimesCutTheFirstFramesBandsByCost) {
  Look look = eyesLook();
  look.setI(P::scene_model, 4);
  look.setI(P::shadow_resolution, 512);
  Renderer a(shaders());
  a.updatePupil(look, -1.0);
  a.beginFrame(look, 96, 64, 4);
  while (!a.advanceFrame(0.0)) {
  }
  ASSERT_TRUE(a.hasBandMeasurement(look, 64));
  a.beginFrame(look, 96, 64, 4);
  const std::vector<int> byCost = a.pendingBandRows();
  a.render(look, 96, 64);
  ASSERT_NE(byCost, (std::vector<int>{0, 16, 32, 48, 64})) << "the head's rows cost the same: nothing to test";

  Renderer b(shaders());
  b.updatePupil(look, -1.0);
  EXPECT_FALSE(b.hasBandMeasurement(look, 64));
  b.adoptStepTimes(a);
  EXPECT_TRUE(b.hasBandMeasurement(look, 64));
  b.beginFrame(look, 96, 64, 4);
  EXPECT_EQ(b.pendingBandRows(), byCost);
  while (!b.advanceFrame(0.0)) {
  }
  EXPECT_TRUE(samePixels(a.readLinear(look), b.readLinear(look)));
}

// A big mesh's preview triangles (render/core/mesh_preview.h; the editor's interaction frames):
// imported with them as the editor imports, a preview frame draws them (other pixels, close to
// the full frame's) and every other frame the full list, bit for bit. As a skin part its shadow
// mask draws them too, in one call or in steps of a triangle budget alike. A part drawn as teeth
// (a preset's override) never uses one, and a scene of small meshes (the default head) renders
// the same either way.
namespace {
struct PreviewScene {
  Look look;
  LoadedSceneAsset loaded;
};
// A UV sphere of 2 × kPreviewMinTriangles named `name` (the part's model follows the name).
PreviewScene previewScene(const std::string& name) {
  PreviewScene p;
  const std::string obj = (fs::temp_directory_path() / (name + "-" + std::to_string(getpid()) + ".obj")).string();
  writeBenchmarkObj(obj, 2 * kPreviewMinTriangles);
  p.look[P::scene_mesh].path = obj;
  p.look.setI(P::shadow_resolution, 512);
  SceneAssetRequest req = sceneAssetRequest(p.look);
  req.previews = true;
  p.loaded = loadSceneAsset(req);
  fs::remove(obj);
  return p;
}
}  // namespace

TEST_F(PerformanceGl, BigMeshesDrawTheirPreviewInPreviewFramesOnly) {
  for (const std::string name : {"scan", "scan-skin"}) {  // a generic surface; skin (its shadow mask)
    SCOPED_TRACE(name);
    PreviewScene ps = previewScene(name);
    Look& look = ps.look;
    ASSERT_EQ(ps.loaded.baseMeshes.size(), 1u);
    const MeshData& mesh = *ps.loaded.baseMeshes[0];
    ASSERT_GT(mesh.indices.size() / 3, kPreviewMinTriangles);
    EXPECT_GT(mesh.previewIndices.size(), 0u);
    EXPECT_LT(mesh.previewIndices.size(), mesh.indices.size() / 2);
    {
      GpuMesh gpu(mesh);
      EXPECT_TRUE(gpu.hasPreview());
      EXPECT_EQ(gpu.triangleCount(true), mesh.previewIndices.size() / 3);
      EXPECT_EQ(gpu.triangleCount(), mesh.indices.size() / 3);
      MeshData plain = mesh;
      plain.previewIndices.clear();
      EXPECT_FALSE(GpuMesh(plain).hasPreview());
      plain.previewIndices = {0, 1, uint32_t(mesh.positions.size())};  // past the vertices: not used
      EXPECT_FALSE(GpuMesh(plain).hasPreview());
    }
    const LoadedSceneAsset asset = ps.loaded;
    Renderer r(shaders());
    r.adoptSceneAsset(asset);
    ASSERT_EQ(applyView(r.sceneParts(look), "face", 1.5f, look), "");
    const std::string part = r.sceneParts(look).parts.at(0).name;
    EXPECT_EQ(r.sceneParts(look).parts.at(0).model, name == "scan" ? ShadingModel::Generic : ShadingModel::Skin);
    const Image full = render(r, look, 120, 80);
    r.setPreviewGeometry(true);
    const Image preview = render(r, look, 120, 80);
    r.setPreviewGeometry(false);
    EXPECT_TRUE(samePixels(full, render(r, look, 120, 80))) << "a full frame after a preview frame differs";
    EXPECT_FALSE(samePixels(full, preview)) << "the preview frame drew the full list";
    size_t covered = 0, coverageChanged = 0;
    double diff = 0.0, sum = 0.0;
    for (size_t i = 3; i < full.pixels.size(); i += 4) {
      covered += full.pixels[i] > 0.5f;
      coverageChanged += (full.pixels[i] > 0.5f) != (preview.pixels[i] > 0.5f);
      if (full.pixels[i] > 0.5f && preview.pixels[i] > 0.5f)
        for (size_t k = 1; k <= 3; ++k) {
          diff += std::abs(full.pixels[i - k] - preview.pixels[i - k]);
          sum += full.pixels[i - k];
        }
    }
    ASSERT_GT(covered, full.pixels.size() / 4 / 10) << "the mesh covers too little of the frame to test";
    // The same silhouette but for its edge pixels (measured 0.4 % of the frame), and the same
    // shading within 1 % (measured 0.03 %: the chords lie a fraction of a cell inside the full
    // mesh's shadow maps, so no acne; a flipped or bridging triangle moves far more).
    EXPECT_LT(coverageChanged, covered / 20) << coverageChanged << " of " << covered << " pixels";
    std::printf("%s: preview differs by %.2f %% of the radiance\n", name.c_str(), 100.0 * diff / sum);
    EXPECT_LT(diff / sum, 0.01);

    // In steps of a triangle budget (the editor's), the same preview frame: its mask too.
    Renderer stepped(shaders());
    RenderOptions o;
    o.shadowTrianglesPerStep = 5000;
    stepped.setOptions(o);
    stepped.adoptSceneAsset(asset);
    stepped.setPreviewGeometry(true);
    stepped.updatePupil(look, -1.0);
    stepped.beginFrame(look, 120, 80, 2);
    int steps = 1;
    while (!stepped.advanceFrame(0.0)) ++steps;
    EXPECT_TRUE(samePixels(preview, stepped.readLinear(look))) << "the preview frame in steps differs";
    if (name == "scan-skin") {  // 400k triangles into the maps and 200k into the mask at 5000 a call
      EXPECT_GT(steps, Renderer::frameSteps(2) + 20) << "the maps and mask were not stepped";
    }

    // Drawn as teeth (a preset's override), the part never uses its preview.
    Look teeth = look;
    ASSERT_EQ(applyOverride("parts." + part + ".model=teeth", teeth), "");
    const Image teethFull = render(r, teeth, 120, 80);
    r.setPreviewGeometry(true);
    EXPECT_TRUE(samePixels(teethFull, render(r, teeth, 120, 80))) << "a teeth part drew its preview";
    r.setPreviewGeometry(false);
  }

  // Small meshes have no preview: the same frame either way.
  Look head = eyesLook();
  head.setI(P::scene_model, 4);
  head.setI(P::shadow_resolution, 512);
  Renderer h(shaders());
  const Image headFull = render(h, head, 96, 64);
  h.setPreviewGeometry(true);
  EXPECT_TRUE(samePixels(headFull, render(h, head, 96, 64)));
}
