// What the performance work (issue 14, docs/PERFORMANCE.md) must not change: a prefiltered
// environment and generated textures read from the disk cache render bit for bit like
// freshly made ones; the editor's refined frame after interaction frames is the full
// render; shadow maps are reused only while what they show is unchanged; a background
// texture job superseded by a newer edit never shows its result. No timings are asserted.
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

using namespace eyetooth;
namespace fs = std::filesystem;

namespace {

// Points EYETOOTH_CACHE_DIR at a fresh, empty folder for the test's lifetime.
class TempCacheDir {
public:
  TempCacheDir() {
    std::string t = (fs::temp_directory_path() / "eyetooth-cache-test-XXXXXX").string();
    if (!mkdtemp(t.data())) throw std::runtime_error("mkdtemp failed");
    dir_ = t;
    if (const char* old = std::getenv("EYETOOTH_CACHE_DIR")) old_ = old, hadOld_ = true;
    setenv("EYETOOTH_CACHE_DIR", dir_.c_str(), 1);
  }
  ~TempCacheDir() {
    if (hadOld_) setenv("EYETOOTH_CACHE_DIR", old_.c_str(), 1);
    else unsetenv("EYETOOTH_CACHE_DIR");
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  const std::string& dir() const { return dir_; }

private:
  std::string dir_, old_;
  bool hadOld_ = false;
};

// The generated eyes under the studio with shadows, AO and textures: every cache in play, small and fast.
Look eyesLook() {
  Look look;
  look.setI(P::scene_model, 1);  // eyes
  look.setI(P::eye_texture_size, 256);
  look.setI(P::shadow_resolution, 256);
  return look;
}

Image render(Renderer& r, const Look& look, int w, int h) {
  r.updatePupil(look, -1.0);
  r.render(look, w, h);
  return r.readLinear(look);
}

// As the editor's renderer: textures made and read off the calling thread.
void useBackgroundTextures(Renderer& r) {
  RenderOptions o;
  o.backgroundTextures = true;
  r.setOptions(o);
}

bool samePixels(const Image& a, const Image& b) {
  return a.width == b.width && a.height == b.height && a.channels == b.channels && a.pixels == b.pixels;
}

}  // namespace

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
  // Another framing (here the head turned) has other costs per row: equal rows, whatever was measured.
  EXPECT_TRUE(stepped.hasBandMeasurement(look, 64));
  EXPECT_FALSE(stepped.hasBandMeasurement(other, 64));
  EXPECT_FALSE(stepped.hasBandMeasurement(look, 48)) << "another height";
  stepped.beginFrame(other, 96, 64, 4);
  EXPECT_EQ(stepped.pendingBandRows(), (std::vector<int>{0, 16, 32, 48, 64}));
  stepped.render(look, 96, 64);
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
    // shading within a few per cent (no self-shadowing of the chords under the full mesh's maps).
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
    if (name == "scan-skin") EXPECT_GT(steps, Renderer::frameSteps(2) + 20) << "the maps and mask were not stepped";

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
