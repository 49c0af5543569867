#include "render/gl/renderer.h"

#include "render/core/band_prior.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "render/core/camera.h"
#include "render/core/interaction.h"
#include "render/core/params.h"
#include "render/gl/pass_background.h"
#include "render/gl/pass_ao.h"
#include "render/gl/pass_composite.h"
#include "render/gl/pass_shadow.h"
#include "render/gl/pass_shadow_mask.h"
#include "render/gl/pass_surface.h"
#include "render/gl/pass_timer.h"
#include "render/gl/pass_tonemap.h"
#include "render/gl/readback_convert.h"
#include "render/gl/shader_program.h"

namespace eyetooth {

namespace {

// The bands of a framing not measured yet: cut where the parts' projected bounds put the cost
// (render/core/band_prior.h) instead of in equal rows. (teeth.frag draws the gums and the
// tongue too: they weigh as the teeth.)
std::vector<int> priorBandRows(const Scene& scene, const Camera& camera, int width, int height, int bands) {
  std::vector<BandPriorPart> parts;
  for (const SceneObject& o : scene.objects) {
    if (!o.mesh || o.material == ET_MATERIAL_HIDDEN) continue;
    BandPriorPart p;
    p.lo = o.mesh->boundsLo();
    p.hi = o.mesh->boundsHi();
    p.model = o.model;
    p.weight = o.fragmentShader == "eye.frag"     ? kBandPriorWeightEye
               : o.fragmentShader == "teeth.frag" ? kBandPriorWeightTeeth
                                                  : kBandPriorWeightDefault;
    parts.push_back(p);
  }
  const glm::mat4 viewProj = camera.projection(float(width) / float(height)) * camera.view();
  const std::vector<double> cost = bandPriorRowCosts(parts, viewProj, width, height);
  std::vector<int> rows(size_t(height) + 1);
  for (int r = 0; r <= height; ++r) rows[size_t(r)] = r;
  return equalCostBands(rows, cost, height, bands);
}

// Whether two looks put the same things at the same pixels (the scene's and camera's
// parameters, parts and blendshapes): the surface pass's cost per row is then the same.
bool sameFraming(const Look& a, const Look& b) {
  for (int i = 0; i < kParamCount; ++i) {
    const std::string& g = paramTable()[i].group;
    if ((g == "scene" || g == "camera") && !(a[P(i)] == b[P(i)])) return false;
  }
  return a.parts == b.parts && a.blendshapes == b.blendshapes;
}

}  // namespace

// The frame's state between its steps.
struct Renderer::Frame {
  Look look;
  int width = 0, height = 0, bands = 1;
  // The next step: 0 scene + shadow maps, 1 skin's shadow mask, kFirstBand.. surface bands, then
  // background + AO estimate, AO blur, composite + tone map.
  int next = 0;
  bool shadowMask = false;      // the mask step drew skin's shadow mask (shadowMaskWanted)
  ShadowMaskCursor maskCursor;  // the mask's progress over its step's calls (a big mesh)
  std::vector<int> rows;        // the bands' row boundaries (bands + 1, bottom up: equalCostBands)
  std::vector<double> bandMs;   // each band's time as advanceFrame measured it (< 0: not measured)
  bool measured = false;        // the rows came from a measurement of this framing (hasBandMeasurement)
  glm::vec2 jitterPx{0.0f};     // the image's sub-pixel offset (beginFrame)
  bool preview = false;         // big meshes' preview triangles (setPreviewGeometry at beginFrame)
  Camera camera;
  Scene scene;
  float pupilMm = 0.0f;       // the pupil of the whole frame (it may move between steps)
  unsigned environment = 0;   // EnvironmentGpu::generation() at the first step
  unsigned textures = 0;      // SceneAssets::textureGeneration() at the first step
  bool restarted = false;     // the last step began the frame again (ran step 0's work instead)
  SurfaceCursor surfaceCursor;  // the band's progress over its step's calls (surfaceMsPerStep)
  double stepSoFarMs = 0.0;     // advanceFrame: the current step's earlier calls, when it repeats
};

Renderer::Renderer(ShaderLibrary& shaders) : shaders_(shaders) {}
Renderer::~Renderer() = default;

void Renderer::render(const Look& look, int width, int height, int surfaceBands) {
  beginFrame(look, width, height, surfaceBands);
  while (!stepFrame()) {
  }
}

void Renderer::beginFrame(const Look& look, int width, int height, int surfaceBands, glm::vec2 jitterPx) {
  frame_.reset();
  if (width < 1 || height < 1 || width > kMaxImageDim || height > kMaxImageDim)
    throw std::runtime_error("image size " + std::to_string(width) + "x" + std::to_string(height) +
                             " is outside 1.." + std::to_string(kMaxImageDim));
  auto f = std::make_unique<Frame>();
  f->look = look;
  f->width = width;
  f->height = height;
  f->bands = std::clamp(surfaceBands, 1, height);
  f->jitterPx = jitterPx;
  f->preview = previewGeometry_;
  // Bands of about equal cost, from the last frame of this height whose bands were all timed.
  // A measurement of another framing (scene, camera, parts, blendshapes: what moves the
  // costly pixels) is not used: equal rows here, which the first step cuts again by the band
  // prior once the scene and camera are known (priorBandRows).
  f->measured = hasBandMeasurement(look, height);
  f->rows = equalCostBands(f->measured ? bandRows_ : std::vector<int>{},
                           f->measured ? bandMs_ : std::vector<double>{}, height, f->bands);
  f->bandMs.assign(size_t(f->bands), -1.0);
  if (f->bands != stepBands_) {
    // The bands are other work now: each is predicted at the old bands' total over the new
    // count (unknown: 0, which advanceFrame predicts at half its budget), the steps around them
    // keep their times.
    std::vector<double> ms(size_t(frameSteps(f->bands)), 0.0);
    if (stepBands_ > 0 && stepMs_.size() == size_t(frameSteps(stepBands_))) {
      double bandsMs = 0.0;
      for (int b = 0; b < stepBands_; ++b) bandsMs += stepMs_[size_t(kFirstBandStep + b)];
      for (int b = 0; b < f->bands; ++b) ms[size_t(kFirstBandStep + b)] = bandsMs / f->bands;
      for (int k = 0; k < kFirstBandStep; ++k) ms[size_t(k)] = stepMs_[size_t(k)];
      for (int k = 1; k <= 3; ++k) ms[ms.size() - size_t(k)] = stepMs_[stepMs_.size() - size_t(k)];
    }
    stepMs_ = std::move(ms);
  }
  stepBands_ = f->bands;
  pendingMs_ = 0.0;
  frame_ = std::move(f);
}

bool Renderer::hasBandMeasurement(const Look& look, int height) const {
  return bandHeight_ == height && bandLook_ && sameFraming(*bandLook_, look);
}

void Renderer::adoptStepTimes(const Renderer& other) {
  stepMs_ = other.stepMs_;
  stepBands_ = other.stepBands_;
  bandRows_ = other.bandRows_;
  bandMs_ = other.bandMs_;
  bandHeight_ = other.bandHeight_;
  bandLook_ = other.bandLook_ ? std::make_unique<Look>(*other.bandLook_) : nullptr;
}

std::vector<int> Renderer::pendingBandRows() const { return frame_ ? frame_->rows : std::vector<int>{}; }

bool Renderer::framePendingFor(const Look& look, int width, int height, glm::vec2 jitterPx) const {
  return frame_ && frame_->width == width && frame_->height == height && frame_->look == look &&
         frame_->jitterPx == jitterPx && frame_->preview == previewGeometry_;
}

bool Renderer::advanceFrame(double budgetMs) {
  using Clock = std::chrono::steady_clock;
  auto msSince = [](Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); };
  const auto start = Clock::now();
  bool first = true;
  while (frame_) {
    const size_t step = size_t(frame_->next);
    // A step never timed (a new size or band count: 0) is predicted at half the budget: it runs
    // first in a UI frame, or after short ones. Predicted at 0, the first refined frame's
    // unknown steps all ran in the UI frame that began them (57-60 ms of steps after 4).
    const double predicted = stepMs_[step] > 0.0 ? stepMs_[step] : 0.5 * budgetMs;
    if (!first && msSince(start) + predicted > budgetMs) return false;
    first = false;
    const auto t = Clock::now();
    const bool done = stepFrame();
    glFinish();  // the step's own time: nothing left queued for later
    // A step that began the frame again ran step 0's work: its time is step 0's (in this step's
    // slot it would mispredict that step's room once).
    const size_t ran = frame_ && frame_->restarted ? 0 : step;
    if (ran != step) pendingMs_ = 0.0;  // and the frame's time is that of the frame begun again
    if (frame_) frame_->restarted = false;
    stepMs_[ran] = msSince(t);  // while a step repeats, its last call: what its next call is predicted at
    pendingMs_ += stepMs_[ran];
    if (done) {
      steppedFrameMs_ = pendingMs_;
      return true;
    }
    Frame& f = *frame_;
    if (ran != step) {
      f.stepSoFarMs = 0.0;
      continue;
    }
    if (f.next == int(step)) {  // this step again (shadow maps, mask or a band in several calls)
      f.stepSoFarMs += stepMs_[step];
      continue;
    }
    // A step done over several calls is predicted whole next time (its first call there may do
    // it all: a band whose compiles are behind it), and the new bands' prediction from the old
    // ones (beginFrame) takes the whole bands.
    const double stepTotalMs = f.stepSoFarMs + stepMs_[step];
    stepMs_[step] = stepTotalMs;
    f.stepSoFarMs = 0.0;
    // A band just ran (a frame begun again from its first step times its bands again).
    const int band = int(step) - kFirstBandStep;
    if (band >= 0 && band < f.bands && f.next == int(step) + 1) {
      // The bands stay as beginFrame cut them, whatever this one cost: the measurement is of
      // this framing (hasBandMeasurement), and re-cutting the rest into equal rows after a
      // mispredicted band (its time is spread evenly over its rows, so a cut inside the eyes
      // predicts badly) put the eyes-and-teeth scene's iris rows into one band of 60-110 ms.
      f.bandMs[size_t(band)] = stepTotalMs;  // (drawn in several calls: surfaceMsPerStep, their sum)
      if (band == f.bands - 1 &&
          std::all_of(f.bandMs.begin(), f.bandMs.end(), [](double ms) { return ms >= 0.0; })) {
        bandRows_ = f.rows;
        bandMs_ = f.bandMs;
        bandHeight_ = f.height;
        bandLook_ = std::make_unique<Look>(f.look);
      }
    }
  }
  return true;
}

bool Renderer::stepFrame() {
  if (!frame_) return true;
  Frame& f = *frame_;
  const Look& look = f.look;
  PassTimer* timer = options_.timer;
  auto pass = [timer](const char* name) {
    if (timer) timer->begin(name);
  };
  const bool baseline = options_.baseline;
  f.restarted = false;
  try {
    // The scene as of this step (others may have built it since: its parts' addresses may have
    // moved, and a finished texture may have replaced one); a frame whose environment or
    // generated textures changed since its first step begins again.
    // Finished background textures are taken at the first step only (their upload starts a frame).
    f.scene = assets_.build(look, f.next == 0);
    if (f.next > 0 && (env_.generation() != f.environment || assets_.textureGeneration() != f.textures)) {
      f.next = 0;
      f.restarted = true;
    }
    if (f.next == 0) {
      f.maskCursor = ShadowMaskCursor();  // (again, for a frame begun again)
      f.surfaceCursor = SurfaceCursor();
      if (options_.allocationMsPerStep > 0.0 && (targets_.width != f.width || targets_.height != f.height)) {
        targets_.ensureSome(f.width, f.height, options_.allocationMsPerStep);
        return false;  // this step again: the rest of the targets, or the shadow maps, in the next call
      }
      targets_.ensure(f.width, f.height);
      glDisable(GL_SCISSOR_TEST);
      f.camera = Camera::fromLook(look);
      f.camera.jitterNdc = 2.0f * f.jitterPx / glm::vec2(float(f.width), float(f.height));
      // No measurement of this framing (hasBandMeasurement): the first frame's bands from where
      // the parts project, narrow over the eyes (the eyes-and-teeth scene's iris rows were one
      // 88 ms band of equal rows).
      if (!f.measured && f.bands > 1) f.rows = priorBandRows(f.scene, f.camera, f.width, f.height, f.bands);
      f.pupilMm = float(pupil_.diameter());
      env_.update(shaders_, look);
      f.environment = env_.generation();
      f.textures = assets_.textureGeneration();
      if (!shadows_) shadows_ = std::make_unique<ShadowMaps>();
    }
    f.scene.pupilDiameterMm = f.pupilMm;
    f.scene.previewGeometry = f.preview;
    f.scene.environment = &env_;
    if (!baseline) f.scene.shadows = shadows_.get();  // the shadow pass draws them, the later passes read them
    if (f.next > 1 && f.shadowMask) f.scene.shadowMask = &targets_.shadowMask;
    if (f.next == 0) {
      // The shadow maps, in several calls of this step when a triangle budget is set (a big mesh).
      if (!baseline) {
        pass("shadow");
        if (!runShadowPass(shaders_, f.scene, look, &env_, *shadows_, options_.shadowTrianglesPerStep,
                           options_.allocationMsPerStep > 0.0)) {
          glBindFramebuffer(GL_FRAMEBUFFER, 0);
          return false;  // this step again
        }
      }
    } else if (f.next == 1) {
      // Not for frames of a few pixels (a 1-pixel-wide frame's mask would be all cleared: lit).
      // Decided at the step's first call; like the shadow maps, in several calls of this step
      // when a triangle budget is set.
      if (!f.maskCursor.started)
        f.shadowMask = !baseline && f.width >= 4 && f.height >= 4 && shadowMaskWanted(f.scene, look);
      if (f.shadowMask) {
        pass("shadow_mask");
        if (!runShadowMaskPass(shaders_, f.scene, f.camera, look, targets_, options_.shadowTrianglesPerStep,
                               &f.maskCursor)) {
          glBindFramebuffer(GL_FRAMEBUFFER, 0);
          return false;  // this step again
        }
      }
    } else if (f.next < kFirstBandStep + f.bands) {
      // Band b of the surface pass: rows [rows[b], rows[b + 1]) (GL rows, bottom up).
      const int b = f.next - kFirstBandStep;
      if (f.bands > 1) {
        const int y0 = f.rows[size_t(b)], y1 = f.rows[size_t(b) + 1];
        glEnable(GL_SCISSOR_TEST);
        glScissor(0, y0, f.width, y1 - y0);
      }
      pass("surface");
      const bool drawn = runSurfacePass(shaders_, f.scene, f.camera, look, targets_,
                                        baseline ? SurfaceShading::Baseline : SurfaceShading::Look, timer,
                                        &f.surfaceCursor, options_.surfaceMsPerStep);
      glDisable(GL_SCISSOR_TEST);
      if (!drawn) {
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        return false;  // this band again: the parts after the cursor
      }
    } else if (f.next < kFirstBandStep + f.bands + 2) {
      // The AO's estimate (after the background), then its blur: two steps. The baseline has none.
      const bool estimate = f.next == kFirstBandStep + f.bands;
      if (estimate && !baseline) {
        pass("background");
        runBackgroundPass(shaders_, f.camera, look, &env_, targets_);
      }
      Look noAo;
      if (baseline) {
        noAo = look;
        noAo.setI(P::ao_enabled, 0);
      }
      runAoPass(shaders_, baseline ? noAo : look, f.camera.projection(float(f.width) / float(f.height)),
                f.camera.view(), targets_, timer, estimate ? AoStage::Estimate : AoStage::Blur);
    } else {
      pass("composite");
      runCompositePass(shaders_, look, targets_);
      pass("tonemap");
      runTonemapPass(shaders_, look, targets_);
      if (timer) timer->end();
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      frame_.reset();
      return true;
    }
  } catch (...) {
    // A pass that threw (a program that does not build) may have left its state: the next frame
    // starts from GL's defaults as the passes expect them.
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_DEPTH_CLAMP);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_CULL_FACE);
    glDepthMask(GL_TRUE);
    glStencilMask(0xFF);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    frame_.reset();
    throw;
  }
  ++f.next;
  return false;
}

void Renderer::invalidateShadows() {
  if (shadows_) {
    shadows_->contents.clear();
    shadows_->drawing = false;
  }
}

int Renderer::shadowRedraws() const { return shadows_ ? shadows_->redraws : 0; }

const SceneParts& Renderer::sceneParts(const Look& look) {
  assets_.setUploadBudgetMs(0.0);
  assets_.build(look, false, false);  // parts only: a finished texture waits for a frame's first step
  return assets_.parts();
}

bool Renderer::prepareScene(const Look& look, double uploadBudgetMs) {
  assets_.setUploadBudgetMs(uploadBudgetMs);
  assets_.build(look, false, false);
  return assets_.complete();
}

std::vector<std::string> Renderer::sceneWarnings() const {
  if (!assets_.hasParts()) return {};
  std::vector<std::string> w = assets_.parts().warnings;
  for (const auto& t : assets_.textureWarnings()) w.push_back(t);
  return w;
}

double Renderer::adaptingRadiance(const Look& look) {
  assets_.setUploadBudgetMs(0.0);
  const Scene scene = assets_.build(look, false, false);
  if (scene.pupilProbes.empty()) return 0.0;
  double sum = 0.0;
  for (const glm::vec3& probe : scene.pupilProbes) {
    for (const LightParams& L : kLightParams) {
      if (!look.b(L.enabled)) continue;
      const glm::vec3 rgb = look.v3(L.color) * look.f(L.intensity);
      const double luminance = 0.2126 * rgb.r + 0.7152 * rgb.g + 0.0722 * rgb.b;  // Rec.709 Y
      glm::vec3 l = look.v3(L.position);
      double e = luminance;
      if (look.i(L.type) == 1) {
        const glm::vec3 d = l - probe;
        e /= std::max(double(glm::dot(d, d)), 1e-12);
        l = d;
      }
      sum += e * std::max(0.0f, glm::dot(glm::normalize(l), scene.faceFront));
    }
  }
  sum /= double(scene.pupilProbes.size()) * 3.14159265358979323846;
  // The environment: E_d is irradiance / π already, i.e. the radiance of an equivalent uniform field.
  env_.update(shaders_, look);  // loads/prefilters once; cheap when nothing changed
  const glm::vec3 ed = env_.diffuseAt(scene.faceFront, look);
  return sum + 0.2126 * ed.r + 0.7152 * ed.g + 0.0722 * ed.b;
}

void Renderer::updatePupil(const Look& look, double dt) {
  const double target = pupilTargetMm(look, adaptingRadiance(look));
  if (dt < 0.0 || look.i(P::pupil_mode) == 1) pupil_.settle(target);
  else pupil_.advance(target, dt, look.f(P::pupil_constriction_time), look.f(P::pupil_dilation_time));
}

Image Renderer::readLinear(const Look& look) const {
  const ReadbackSource src = floatReadbackSource(targets_.composited);
  return linearFromRaw(readTextureBytes(src), src, look);
}

const char* aovName(Aov a) {
  switch (a) {
    case Aov::Diffuse: return "diffuse";
    case Aov::Specular: return "specular";
    case Aov::Ao: return "ao";
    case Aov::Normal: return "normal";
    case Aov::Depth: return "depth";
    case Aov::MaterialId: return "material";
  }
  return "?";
}

std::vector<Aov> Renderer::availableAovs() const {
  return {Aov::Diffuse, Aov::Specular, Aov::Ao, Aov::Normal, Aov::Depth, Aov::MaterialId};
}

Image Renderer::readAov(Aov aov, const Look& look) const {
  const ReadbackSource src = aovReadbackSource(aov, targets_);
  return aovFromRaw(aov, readTextureBytes(src), src, look);
}

Image Renderer::readDisplay() const {
  const ReadbackSource src = displayReadbackSource(targets_);
  return displayFromRaw(readTextureBytes(src), src.width, src.height);
}

}  // namespace eyetooth
