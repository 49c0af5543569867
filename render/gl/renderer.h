// The frame: scene -> surface pass -> tone-map pass, into the renderer's own
// framebuffers. The same code runs in the editor, the CLI and the tests; it
// needs a current GL 4.5 context and never knows whether it is headless.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "render/gl/environment_gpu.h"
#include "render/gl/frame_targets.h"
#include "render/core/pupil.h"
#include "render/core/image.h"
#include "render/gl/scene.h"

namespace eyetooth {

class Look;
class PassTimer;
class ShaderLibrary;
class ShadowMaps;

// Largest accepted output width or height, in pixels.
constexpr int kMaxImageDim = 16384;

// Arbitrary output variables a frame can provide besides the beauty image.
enum class Aov {
  Diffuse,     // RGB: D terms (all lights + environment), linear × exposure
  Specular,    // RGB: S terms
  Ao,          // R: ambient occlusion factor in [0,1] (1 = unoccluded)
  Normal,      // RGB: world-space shading normal in [-1,1]
  Depth,       // R: distance from the camera plane, scene units (background: +inf -> 0 with alpha 0)
  MaterialId,  // R: ET_MATERIAL_* as a float
};
const char* aovName(Aov a);  // EXR layer name: "diffuse", "specular", "ao", "normal", "depth", "material"

// How frames are drawn besides their look: what the bench varies.
struct RenderOptions {
  // The bench's baseline: the same opaque geometry with surface_baseline.frag (Lambert +
  // unnormalized Blinn-Phong), then composite and tone map; no shadows, environment
  // background, AO or overlays.
  bool baseline = false;
  PassTimer* timer = nullptr;  // when set, each pass runs inside a GL timer query of its name
  // Generated textures of new parameters made off this thread, the old ones shown meanwhile, and
  // the parts' texture files read there (SceneAssets::setBackgroundTextures; the editor). A
  // frame still waits for textures its scene has none of yet; prepareScene() does not.
  bool backgroundTextures = false;
  // Shadow maps and skin's shadow mask drawn in steps of about this many triangles
  // (runShadowPass, runShadowMaskPass; the refined frame's first and second steps repeat until
  // they are done), 0: in one. The editor sets it, so that a big mesh's maps and mask never hold
  // one UI frame for long; a whole render() is the same either way.
  size_t shadowTrianglesPerStep = 0;
  // Storage of a new size (the frame targets: FrameTargets::ensureSome; the shadow maps)
  // allocated in calls of about this many ms of the frame's first step, which repeats until
  // it is all there, and apart from the maps' drawing; 0: at once. The editor sets it: a view's
  // first frame at 1280×720 allocated 85 ms of targets and 20 ms of maps in the step that drew the
  // maps (the A/B views' opening, 228 ms). A whole render() is the same either way.
  double allocationMsPerStep = 0.0;
  // A surface band's parts drawn in calls of about this many ms each (runSurfacePass's msPerCall,
  // the time since the call began: llvmpipe compiles a program's draw-time variant inside its
  // first draw), the band's step repeating until they are all drawn; 0: in one. The editor sets it: the
  // startup's first interaction frame drew every material for the first time in one 80 ms step.
  // A whole render() is the same either way.
  double surfaceMsPerStep = 0.0;
};

class Renderer {
public:
  explicit Renderer(ShaderLibrary& shaders);
  ~Renderer();

  // Renders one frame of `look` at w×h (1..kMaxImageDim) with the current pupil state:
  // beginFrame(look, w, h, surfaceBands) and every step (the same image for any band count).
  void render(const Look& look, int width, int height, int surfaceBands = 1);
  // The same frame in steps (the editor's refined frame at rest, issue 14: no UI frame longer
  // than ~100 ms on a CPU rasterizer): the scene, environment and shadow maps; skin's shadow
  // mask (render/gl/pass_shadow_mask.h, when the look asks for one); the surface pass
  // in `surfaceBands` horizontal bands (scissored: its clears and draws touch one band each; of
  // about equal cost, after the last frame of the height that advanceFrame timed:
  // equalCostBands);
  // background and the AO estimate; the AO blur; composite and tone map. Each stepFrame() runs one step and returns true
  // when the frame is complete (bit for bit the frame render() makes). Until then the frame
  // targets hold a partial frame: show a copy of the last display texture meanwhile. render()
  // or a new beginFrame() drops a pending frame; a step that throws drops it and rethrows.
  // The look is copied, and each step takes the scene's parts afresh (others may build the
  // scene between steps: the pupil's probes, the editor's parts list); the frame begins again
  // from its first step when the environment or a generated texture was replaced meanwhile.
  // After an edit, begin again.
  // `jitterPx`: the whole image moved by this sub-pixel offset (x right, y up, pixels; Camera::
  // jitterNdc), for the viewport's accumulated antialiasing at rest; shadow maps do not change.
  void beginFrame(const Look& look, int width, int height, int surfaceBands, glm::vec2 jitterPx = glm::vec2(0.0f));
  bool stepFrame();
  bool framePending() const { return frame_ != nullptr; }
  // Whether a frame of `look` at this height would cut its bands by a measurement (the last timed
  // frame had the same height and framing); without one they are cut by the band prior
  // (render/core/band_prior.h: where the parts project, weighted by shader), a coarser guess:
  // the editor asks for more bands then.
  bool hasBandMeasurement(const Look& look, int height) const;
  // Takes `other`'s measured step and band times as this renderer's own (the A/B views: B's
  // first frame cut and paced by A's costs, which are alike; with none of its own, its bands
  // were equal in rows and the one through the eyes ran 40 ms over a UI frame's budget).
  void adoptStepTimes(const Renderer& other);
  // The pending frame's band boundaries (bands + 1 rows, bottom up), empty when none is pending.
  // Without a measurement they are equal rows until the first step replaces them by the prior's.
  std::vector<int> pendingBandRows() const;
  // A frame of this look and size is pending (go on with advanceFrame rather than begin again).
  bool framePendingFor(const Look& look, int width, int height, glm::vec2 jitterPx = glm::vec2(0.0f)) const;
  // Runs the pending frame's steps, each glFinish()ed, while the next one (as long as the same
  // step took last time) fits `budgetMs`; at least one. True when the frame is complete.
  bool advanceFrame(double budgetMs);
  // All the steps' time of the last frame advanceFrame() completed, ms (0: none yet).
  double steppedFrameMs() const { return steppedFrameMs_; }
  // Each step's time as advanceFrame() last measured it, ms (frameSteps(bands) entries; 0: never
  // run). A step run over several calls has their sum; so a frame's add up to steppedFrameMs().
  const std::vector<double>& stepTimesMs() const { return stepMs_; }
  // Steps of a frame of `surfaceBands` bands (beginFrame).
  static int frameSteps(int surfaceBands) { return kFirstBandStep + surfaceBands + 3; }
  static constexpr int kFirstBandStep = 2;  // the surface pass's first band (after shadow maps and mask)
  void setOptions(const RenderOptions& options) {
    options_ = options;
    assets_.setBackgroundTextures(options.backgroundTextures);
  }
  const RenderOptions& options() const { return options_; }
  // Frames begun from now on draw big meshes' preview triangles in their surface pass and skin's
  // shadow mask (GpuMesh: a mesh of more than kPreviewMinTriangles, render/core/mesh_preview.h),
  // or their full lists (the default). The editor's interaction frames (a 500k-triangle mesh's
  // camera drag: every vertex shaded whatever the frame's size). A scene of smaller meshes
  // renders the same either way. Shadow maps always draw the full lists.
  void setPreviewGeometry(bool on) { previewGeometry_ = on; }
  bool previewGeometry() const { return previewGeometry_; }
  // The shadow maps are redrawn only when what they show changes (render/gl/pass_shadow.h);
  // this forces the next frame to redraw them (the bench measures their cost).
  void invalidateShadows();
  int shadowRedraws() const;  // frames that redrew the shadow maps so far

  // Moves the pupil towards the diameter the look's light calls for over dt
  // seconds (editor: the frame time); dt < 0 settles it at once (CLI, turntables).
  void updatePupil(const Look& look, double dt);
  double pupilDiameterMm() const { return pupil_.diameter(); }
  // Radiance (scene units, Rec.709 luminance) adapting the pupil: illuminance at the
  // corneal apices from the look's lights over π (a uniform field of luminance L gives
  // E = πL), plus the environment's E_d towards the face front.
  double adaptingRadiance(const Look& look);

  // Linear radiance × 2^post.exposure, RGBA (alpha: coverage), NaN/Inf-free.
  Image readLinear(const Look& look) const;
  // Tone-mapped, sRGB-encoded values in [0,1], RGBA.
  Image readDisplay() const;
  // The AOVs the current frame provides, and one of them as a 4-channel image
  // (unused channels 0, alpha = coverage). Throws for an AOV not available.
  std::vector<Aov> availableAovs() const;
  Image readAov(Aov aov, const Look& look) const;
  // The display texture of the last frame (the editor's viewport shows it).
  const Texture2D& displayTexture() const { return targets_.display; }
  const FrameTargets& targets() const { return targets_; }
  // The environment light (status: error(), warning(), timing()); reloaded when env.path changes.
  EnvironmentGpu& environment() { return env_; }
  const EnvironmentGpu& environment() const { return env_; }
  // The parts of the last frame's scene (what `eyetooth scene show` and the editor list).
  // Builds the scene for `look` first (throws like render() when its mesh cannot be loaded).
  const SceneParts& sceneParts(const Look& look);
  // The scene's loaded file (SceneBuilder::hasAsset, adoptAsset): the editor imports a mesh on a
  // worker and hands it over, so the build on the GL thread imports nothing.
  bool hasSceneAsset(const std::string& key) const { return assets_.hasAsset(key); }
  void adoptSceneAsset(LoadedSceneAsset loaded) { assets_.adoptAsset(std::move(loaded)); }
  LoadedSceneAsset sceneAsset() const { return assets_.loadedAsset(); }  // (SceneBuilder::loadedAsset)
  // Warnings of the last frame's scene: unknown blendshape and part names, missing textures.
  std::vector<std::string> sceneWarnings() const;
  // A generated texture is being made off the thread (backgroundTextures), or is done and
  // waits for the next render() to show it.
  bool texturesPending() const { return assets_.texturesPending(); }
  bool texturesReady() const { return assets_.texturesReady(); }
  // Builds the scene for `look` without waiting: true when every texture it binds is there, so a
  // frame of it starts without waiting; false while backgroundTextures still reads a texture the
  // scene has none of yet (a scene's first iris, a new part's files: the editor keeps its last
  // image meanwhile and asks again next UI frame). Throws like sceneParts().
  // Uploads of textures the worker read take at most about `uploadBudgetMs` of a call (at least
  // one a call), so a new head's big maps arrive over several UI frames.
  bool prepareScene(const Look& look, double uploadBudgetMs = 25.0);
  // Files of the parts' textures are being read off the thread (backgroundTextures).
  bool partTexturesPending() const { return assets_.partTexturesPending(); }
  // What reads the parts' texture files (SceneAssets::setTextureLoader; tests).
  void setTextureLoader(SceneAssets::TextureLoader loader) { assets_.setTextureLoader(std::move(loader)); }
  // Whether the last frame's scene has eyes (the pupil adapts only then).
  bool sceneHasEyes() const { return assets_.hasParts() && !assets_.parts().eyes.empty(); }

private:
  ShaderLibrary& shaders_;
  SceneAssets assets_;
  FrameTargets targets_;
  EnvironmentGpu env_;
  PupilState pupil_;
  RenderOptions options_;
  std::unique_ptr<ShadowMaps> shadows_;  // created with the first frame (needs the GL context)
  struct Frame;
  std::unique_ptr<Frame> frame_;  // the frame in steps (beginFrame), or null
  // advanceFrame: each step's time in the last frame, all of its calls (while it repeats, its
  // last call's), ms (for the bands of stepBands_)
  std::vector<double> stepMs_;
  int stepBands_ = 0;
  // The last frame whose bands advanceFrame timed all: their boundaries, times and the height.
  std::vector<int> bandRows_;
  std::vector<double> bandMs_;
  int bandHeight_ = 0;
  std::unique_ptr<Look> bandLook_;  // its look: a measurement of another framing is not used
  double pendingMs_ = 0.0, steppedFrameMs_ = 0.0;
  bool previewGeometry_ = false;
};

}  // namespace eyetooth
