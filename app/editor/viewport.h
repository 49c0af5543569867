// The viewport: the look rendered by render/'s Renderer (the same code as
// `eyetooth render`) at the viewport's pixel size, mouse navigation, and the
// A/B split / difference view with a second Renderer sharing the shaders.
#pragma once
#include <chrono>
#include <deque>
#include <functional>
#include <string>

#include "app/editor/compare_pass.h"
#include "app/editor/shader_warmup.h"
#include "app/editor/editor_state.h"
#include "app/editor/reference_view.h"
#include "render/core/interaction.h"
#include "render/gl/pass_accumulate.h"
#include "render/gl/renderer.h"

namespace eyetooth::editor {

struct ViewportRenderers {
  // `wake`: called from the reference's worker thread when it has a new image (wakes the event loop).
  explicit ViewportRenderers(ShaderLibrary& shaders, std::function<void()> wake = {})
      : shaders(shaders), a(shaders), b(shaders), reference(std::move(wake)) {
    RenderOptions o;
    o.backgroundTextures = true;  // new iris/sclera textures are made off the UI thread
    o.shadowTrianglesPerStep = kShadowTrianglesPerStep;
    o.allocationMsPerStep = kAllocationMsPerStep;
    o.surfaceMsPerStep = kSurfaceMsPerStep;
    a.setOptions(o);
    b.setOptions(o);
    // A new environment map prefilters in steps of about this long between frames, the previous
    // one shown meanwhile (EnvironmentGpu::setStepBudgetMs; ~0.75 s uncached on llvmpipe).
    a.environment().setStepBudgetMs(kEnvironmentStepMs);
    b.environment().setStepBudgetMs(kEnvironmentStepMs);
  }
  static constexpr double kEnvironmentStepMs = 30.0;
  // Shadow-map triangles per step of a refined frame: ~5k triangles/ms into the default maps on
  // llvmpipe (a 500k-triangle head's two maps were 186 ms in one step), so about 30 ms.
  static constexpr size_t kShadowTrianglesPerStep = 150000;
  // A new size's frame targets and shadow maps allocated in calls of about this many ms
  // (RenderOptions::allocationMsPerStep: a view's first frame at 1280×720 zero-fills ~105 ms).
  static constexpr double kAllocationMsPerStep = 30.0;
  // A surface band's draws in calls of about this many ms each (RenderOptions::surfaceMsPerStep):
  // the first frame of a material in a new state compiles llvmpipe's variants in its draws
  // (startup's first interaction frame: 80 ms in one step, every material at once).
  static constexpr double kSurfaceMsPerStep = 20.0;
  // The startup's interaction frame (renderViewport: the first image, its programs' variants
  // compiled, the first drag's divisor) renders its surface pass in this many bands, a step each.
  static constexpr int kWarmFrameBands = 3;
  // The refined frame at rest renders in steps (Renderer::beginFrame: the surface pass in bands)
  // of about this many ms per UI frame (less what the scene rebuild and the environment took of
  // it), the last complete image (shownA) up meanwhile; a band
  // aims at kBandMs. The A/B views step A's frame and then B's; interaction frames and
  // screenshots render whole.
  static constexpr double kFrameStepMs = 50.0;
  static constexpr double kBandMs = 30.0;
  bool refining() const { return a.framePending(); }
  // The viewport at rest averages this many frames, each jittered by a sub-pixel offset
  // (accumulationJitter), into the image shown: antialiased edges ~kAaSamples frames after the
  // refined one (the first sample). A change starts again from the refined frame.
  static constexpr int kAaSamples = 8;
  int aaSamples = 0;  // samples in `accumulate` (0: none, e.g. after an interaction frame)
  bool antialiasing() const { return aaSamples > 0 && aaSamples < kAaSamples; }
  AccumulatePass accumulate;
  bool environmentPending() const { return a.environment().pending() || b.environment().pending(); }
  bool environmentLoading() const { return a.environment().loading() || b.environment().loading(); }
  ShaderLibrary& shaders;
  Renderer a, b;
  ComparePass compare;
  ReferenceDisplay reference;  // B when it is the path-traced reference
  BackgroundJob<LoadedSceneAsset> meshImports;  // a mesh file imported off the UI thread (syncScene)
  // What a and b last completed (shownA, shownB hold their images), so that an unchanged look is
  // not rendered again.
  struct ShownFrame {
    Look look;
    int width = 0, height = 0;
    unsigned environment = 0;  // the EnvironmentGpu generation it rendered with
    bool valid = false;
    // Whether it still shows `l` at w×h (environment and textures aside).
    bool shows(const Look& l, int w, int h) const { return valid && width == w && height == h && look == l; }
  };
  ShownFrame frameA, frameB;
  // The scene's first textures are still being read on a worker (Renderer::prepareScene): the
  // last image (or, with none yet, a "loading" fill) stays up and nothing renders.
  bool sceneLoading = false;
  // A first start on this GL driver compiles the first frames' shader variants in child
  // processes (shader_warmup.h) and draws nothing until they end; `shaderWarmup` false (the
  // edit command's --no-shader-warmup) draws at once.
  ShaderWarmup warmup;
  bool shaderWarmup = true;
  // Shader variants compile in warm-up processes now (the first start's, or a bake's:
  // bake_job.h): the viewport draws nothing, and the main loop leaves the cores to them.
  // (The state as stepShaderWarmup last polled it: it reports the warm-up's end.)
  bool shadersCompiling() const { return warmup.state() == ShaderWarmup::State::Running || bakeCompilingShaders(); }
  bool verbose = false;  // the edit command's --verbose: the warm-up's start and end on stderr
  // Whether Mesa's cache held entries before the editor's GL context made its folder
  // (mesaShaderCacheHasEntries): without them a stamp is stale.
  bool mesaCacheHadEntries = true;
  // Program keys to build ahead of their first frame, a few per UI frame (prebuildPrograms):
  // the last session's (loadProgramRecord), read while the scene's textures are, and, when a
  // warm-up ran, its children's in front of them.
  std::deque<std::string> prebuild;
  // The first this many of `prebuild` are the warm-up children's: the warm-up frame waits for
  // them (the programs of the frames it and the refined frame draw).
  size_t prebuildAhead = 0;
  // The program records the warm-up's children write (warmupCommands), read into `prebuild`
  // when they end.
  std::vector<std::string> warmupRecords;
  // The warm-up interaction frame is in its steps (one a UI frame), and their time so far.
  bool warming = false;
  double warmMs = 0.0;
  int warmDeferred = 0;  // UI frames the next warm-up step waited for room
  Texture2D shownA;            // what the viewport shows: a copy of A's last complete frame
                               // (before the first: the warm-up interaction frame)
  Texture2D shownB;            // B's last complete frame (the A/B views; B renders in steps too)
  std::string renderError;   // why the last frame could not render ("" when fine)
  double renderMs = 0.0;     // CPU+GPU time of the last render (glFinish'd)
  InteractionScale interaction;  // the interaction frames' divisor, adapted to their times
  // This UI frame rendered an interaction frame: the main loop records its render and the rest of
  // the UI frame's work (InteractionScale::record), since 30 fps is the window's (its ImGui
  // drawing, ~6.5 ms at 1600x900 on llvmpipe, comes on top of the render), and clears it.
  bool interactionRendered = false;
  bool interactionWarm = false;  // an interaction frame was rendered once (its programs exist)
  int width = 0, height = 0; // viewport image size in pixels
  double lastPupilUpdate = -1.0;  // seconds (steady clock) of the last pupil update; < 0: settle next
  // When this UI frame's viewport work began (drawViewport): the refined frame's step gets
  // kFrameStepMs less what the scene's rebuild and the environment's step took of it.
  std::chrono::steady_clock::time_point uiFrameStart = std::chrono::steady_clock::now();
  void invalidate() { frameA.valid = frameB.valid = false; }
};

// Draws into the current ImGui window: toolbar, image, overlays. Writes the
// requested screenshot after rendering.
void drawViewport(EditorState& s, ViewportRenderers& r);

// Builds the scene of the look when it changed and reports it (scene_actions.h:
// sceneBuilt, or sceneFailed, which takes the change back), before the viewport renders.
void syncScene(EditorState& s, ViewportRenderers& r);

// The programs this session used (ShaderLibrary::usedKeys, first used first), recorded at exit in
// eyetoothCacheDir("programs")/editor.txt, one key a line, written atomically; the next start
// reads them into `prebuild` (at most kMaxProgramRecord; a missing or bad file: none). What
// no longer builds is skipped. A session that used none leaves the record as it was.
constexpr size_t kMaxProgramRecord = 256;
void loadProgramRecord(ViewportRenderers& r);
void saveProgramRecord(const ViewportRenderers& r);
// Builds programs of `prebuild` until `budgetMs` of this UI frame is spent.
void prebuildPrograms(ViewportRenderers& r, double budgetMs);

// Renders A (and B when comparing) at w×h if anything changed; returns the
// texture the viewport shows. Throws what Renderer::render throws.
const Texture2D& renderViewport(EditorState& s, ViewportRenderers& r, int w, int h);

}  // namespace eyetooth::editor
