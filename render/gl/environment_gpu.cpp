#include "render/gl/environment_gpu.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <optional>
#include <stdexcept>

#include "render/core/background_job.h"
#include "render/core/environment.h"
#include "render/core/environment_cache.h"
#include "render/gl/gl_context.h"
#include "render/gl/gl_objects.h"
#include "render/core/params.h"
#include "render/gl/shader_program.h"
#include "shaders/common_constants.h"

namespace eyetooth {

namespace {

struct GlTexture {
  GLuint id = 0;
  GlTexture() = default;
  explicit GlTexture(GLenum target) { glCreateTextures(target, 1, &id); }
  ~GlTexture() { if (id) glDeleteTextures(1, &id); }
  GlTexture(GlTexture&& o) noexcept : id(o.id) { o.id = 0; }
  GlTexture& operator=(GlTexture&& o) noexcept { std::swap(id, o.id); return *this; }
};

int mipCount(int size) {
  int n = 1;
  while (size > 1) { size /= 2; ++n; }
  return n;
}

// Face size of the unfiltered cube: about one texel per map pixel at the equator
// (width / 4), a power of two in 64..ET_ENV_SOURCE_MAX_SIZE.
int sourceSizeFor(int mapWidth) {
  int s = 64;
  while (s < mapWidth / 4 && s < ET_ENV_SOURCE_MAX_SIZE) s *= 2;
  return s;
}

// How each specular level j (k_j = ET_ENV_K_MAX / 2^(j/2), lobe exponent n = k_j / 4) is made.
// k >= 64 (j <= 10): a grid quadrature around r from the source mips (~110 trilinear reads per
// texel, see env_prefilter.frag). Wider lobes (sigma ~ 1/sqrt(n) rad >= 17 deg): brute force
// over 32^2 source faces (2.8 deg texels: a sun moves by at most 1.4 deg).
struct LevelPlan { bool bruteForce; int sourceFace; };
LevelPlan planFor(int j) {
  if (j <= 10) return {false, 0};
  return {true, 32};
}

class Stopwatch {
public:
  Stopwatch() { glFinish(); t_ = std::chrono::steady_clock::now(); }
  double lapMs() {
    glFinish();
    const auto now = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - t_).count();
    t_ = now;
    return ms;
  }
private:
  std::chrono::steady_clock::time_point t_;
};

}  // namespace

struct EnvironmentGpu::Textures {
  int sourceSize = 0;
  GlTexture source{GL_TEXTURE_CUBE_MAP};        // RGBA32F, full mip chain
  GlTexture diffuse{GL_TEXTURE_CUBE_MAP};       // RGBA32F, ET_ENV_DIFFUSE_SIZE
  GlTexture specular{GL_TEXTURE_CUBE_MAP_ARRAY};// RGBA32F, ET_ENV_SPEC_LAYERS x ET_ENV_SPEC_MIPS
};

// The CPU half of a new environment, made on the loader's worker in the editor
// (setStepBudgetMs) or inline: the map, its dominant light, and the disk cache's levels when an
// earlier run stored them for the same map, programs and device.
struct EnvironmentGpu::Prepared {
  std::string key;   // environmentKey() of the request
  EnvironmentMap map;  // on a cache hit: its source and nonFiniteTexels only
  DominantLight dominant;
  std::string cacheKey;
  int sourceSize = 0, specSize = 0;
  std::shared_ptr<PrefilteredEnvironment> cached;  // null: a miss, the levels are computed
  std::string error;  // the worker's failure (one line naming the file), else ""
};

// The prefilter's programs, built on the GL thread before any load (a shader error leaves the
// current environment untouched). The library keeps them alive.
struct EnvironmentGpu::Programs {
  ShaderProgram* toCube = nullptr;
  ShaderProgram* brute = nullptr;
  ShaderProgram* grid = nullptr;
};

// A prefilter in steps (EnvironmentGpu::setStepBudgetMs): the new textures, the state the steps
// share, and the steps themselves in order. Each step sets all the GL state it uses, so the
// renderer may draw frames with the previous environment between two steps.
struct EnvironmentGpu::Job {
  std::unique_ptr<Textures> tex;
  Prepared prepared;   // the map (freed once uploaded) or the cache's levels (freed once uploaded)
  Texture2D equirect;  // the map on the GPU (not made on a cache hit)
  GLuint faces = 0;    // the source cube's faces as a 2D array (brute-force reads)
  GLuint fbo = 0;
  EnvironmentTiming timing;
  std::vector<float> diffuseTexels;
  std::vector<std::function<void(Job&)>> steps;
  size_t next = 0;
  size_t soloSteps = 0;  // the first steps run one per call (the storage's: their cost varies)
  ~Job() {
    if (faces) glDeleteTextures(1, &faces);
    if (fbo) glDeleteFramebuffers(1, &fbo);
  }
};

namespace {

// Face size of the specular chain's mip 0 for a source cube of `sourceSize`: no more texels than
// the source has (maps up to 256 wide give 64^2).
int specSizeFor(int sourceSize) { return std::min(ET_ENV_SPEC_SIZE, sourceSize); }

}  // namespace

EnvironmentGpu::Programs EnvironmentGpu::prefilterPrograms(ShaderLibrary& shaders) {
  return {&shaders.get({"post_fullscreen.vert", "env_equirect_to_cube.frag", {}}),
          &shaders.get({"post_fullscreen.vert", "env_prefilter.frag", {"ET_PREFILTER_BRUTE_FORCE"}}),
          &shaders.get({"post_fullscreen.vert", "env_prefilter.frag", {}})};
}

// The device and the prefilter programs' sources (read on the GL thread; the key itself is
// hashed on the worker).
std::string EnvironmentGpu::cacheContext(ShaderLibrary& shaders, const Programs& progs) {
  const GlInfo device = queryGlInfo();
  std::string context = device.renderer + "|" + device.version;
  for (const ShaderProgram* prog : {progs.toCube, progs.brute, progs.grid})
    for (const std::string& f : prog->files()) context += "|" + f + "\n" + shaders.sources().read(f).value_or("");
  return context;
}

namespace {

std::string nonFiniteWarning(const std::string& key, size_t texels) {
  return texels ? "'" + key + "': " + std::to_string(texels) + " NaN/Inf values replaced by 0" : "";
}

// Rows per step of a brute-force face (each output texel reads every texel of 6 source faces):
// a 32^2 face from 32^2 source faces costs ~35 ms on llvmpipe (2 cores), so it is drawn in
// halves under a scissor, each below the editor's step budget. The output is the same.
int bruteBands(int size) { return size >= 32 ? 2 : 1; }

}  // namespace

EnvironmentGpu::EnvironmentGpu()
    : loader_(std::make_unique<BackgroundJob<Prepared>>()),
      cacheWriter_(std::make_unique<BackgroundJob<bool>>()),
      mapLoader_(loadLookEnvironment) {}
EnvironmentGpu::~EnvironmentGpu() = default;

bool EnvironmentGpu::valid() const { return tex_ != nullptr; }
int EnvironmentGpu::sourceFaceSize() const { return tex_ ? tex_->sourceSize : 0; }

EnvironmentGpu::Prepared EnvironmentGpu::prepare(std::string key, EnvironmentMap map, const std::string& context) {
  const Image& img = map.equirect;
  if (img.width < 1 || img.height < 1 || img.channels != 4)
    throw std::runtime_error("'" + map.source + "': environment image is empty");
  Prepared p;
  p.key = std::move(key);
  p.dominant = dominantLight(map);
  p.sourceSize = sourceSizeFor(img.width);
  p.specSize = specSizeFor(p.sourceSize);
  // The disk cache (render/core/environment_cache.h): the prefilter's output depends on the
  // map, the programs' sources and the device.
  p.cacheKey = environmentCacheKey(map, context);
  auto cached = std::make_shared<PrefilteredEnvironment>();
  if (readCachedEnvironment(p.cacheKey, *cached) && cached->sourceSize == p.sourceSize && cached->specSize == p.specSize &&
      int(cached->source.size()) == mipCount(p.sourceSize) && int(cached->specular.size()) == ET_ENV_SPEC_MIPS) {
    p.cached = std::move(cached);  // a hit needs the levels, not the map's texels
    p.map.source = map.source;
    p.map.nonFiniteTexels = map.nonFiniteTexels;
  } else {
    p.map = std::move(map);
  }
  return p;
}

void EnvironmentGpu::upload(ShaderLibrary& shaders, const EnvironmentMap& map) {
  const Programs progs = prefilterPrograms(shaders);
  job_ = startJob(prepare(map.source, map, cacheContext(shaders, progs)), progs, nullptr);
  runSteps(0.0);
}

// The GL half: the new textures' storage, then the steps that fill them (the map's upload first).
std::unique_ptr<EnvironmentGpu::Job> EnvironmentGpu::startJob(Prepared prepared, const Programs& progs,
                                                              BackgroundJob<bool>* writer) {
  auto job = std::make_unique<Job>();
  job->tex = std::make_unique<Textures>();
  job->prepared = std::move(prepared);
  Textures& t = *job->tex;
  t.sourceSize = job->prepared.sourceSize;
  const int S = t.sourceSize, specSize = job->prepared.specSize;
  static_assert(ET_ENV_SPEC_LAYERS == ET_ENV_SPEC_LEVELS - ET_ENV_SPEC_LEVELS_PER_MIP * (ET_ENV_SPEC_MIPS - 1));
  const int specMips = ET_ENV_SPEC_MIPS, sourceMips = mipCount(S);

  // The textures' storage, two steps of their own (llvmpipe zero-fills it: ~35 ms for a 2k map's,
  // which in one UI frame with a refined frame's step went past 100 ms).
  job->steps.push_back([=](Job& j) {
    glTextureStorage2D(j.tex->source.id, sourceMips, GL_RGBA32F, S, S);
    glTextureParameteri(j.tex->source.id, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTextureParameteri(j.tex->source.id, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureStorage2D(j.tex->diffuse.id, 1, GL_RGBA32F, ET_ENV_DIFFUSE_SIZE, ET_ENV_DIFFUSE_SIZE);
    glTextureParameteri(j.tex->diffuse.id, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(j.tex->diffuse.id, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glFinish();
  });
  job->steps.push_back([=](Job& j) {
    glTextureStorage3D(j.tex->specular.id, specMips, GL_RGBA32F, specSize, specSize, 6 * ET_ENV_SPEC_LAYERS);
    glTextureParameteri(j.tex->specular.id, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
    glTextureParameteri(j.tex->specular.id, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(j.tex->specular.id, GL_TEXTURE_MAX_LEVEL, specMips - 1);
    glFinish();  // the zero-fill is this step's time
  });
  job->soloSteps = job->steps.size();

  if (job->prepared.cached) {  // a hit: the stored levels, in one step
    job->steps.push_back([=](Job& j) {
      Stopwatch c;
      const PrefilteredEnvironment& cached = *j.prepared.cached;
      for (int m = 0; m < sourceMips; ++m) {
        const int size = std::max(1, S >> m);
        glTextureSubImage3D(j.tex->source.id, m, 0, 0, 0, size, size, 6, GL_RGBA, GL_FLOAT, cached.source[size_t(m)].data());
      }
      glTextureSubImage3D(j.tex->diffuse.id, 0, 0, 0, 0, ET_ENV_DIFFUSE_SIZE, ET_ENV_DIFFUSE_SIZE, 6, GL_RGBA, GL_FLOAT,
                          cached.diffuse.data());
      for (int m = 0; m < specMips; ++m) {
        const int size = std::max(1, specSize >> m);
        glTextureSubImage3D(j.tex->specular.id, m, 0, 0, 0, size, size, 6 * ET_ENV_SPEC_LAYERS, GL_RGBA, GL_FLOAT,
                            cached.specular[size_t(m)].data());
      }
      j.diffuseTexels = cached.diffuse;
      j.prepared.cached.reset();
      j.timing.cacheMs = c.lapMs();
      j.timing.fromCache = true;
    });
    return job;
  }

  glCreateFramebuffers(1, &job->fbo);
  // The GL state every step starts from: no depth, culling, blending or scissor, seamless cube
  // filtering, the step's framebuffer.
  auto begin = [](Job& j) {
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    glBindFramebuffer(GL_FRAMEBUFFER, j.fbo);
  };
  auto end = [] {
    glDisable(GL_SCISSOR_TEST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  };
  // One cube face of `tex` (level, layer base) with `prog` (its uniforms set by the caller);
  // rows [y0, y1) of it under a scissor when that is not the whole face.
  auto renderFace = [](Job& j, ShaderProgram& prog, GLuint tex, int level, int layerBase, int size, int face, int y0,
                       int y1) {
    glUniform1f(prog.uniform("u_size"), float(size));
    glViewport(0, 0, size, size);
    if (y0 > 0 || y1 < size) {
      glEnable(GL_SCISSOR_TEST);
      glScissor(0, y0, size, y1 - y0);
    }
    glNamedFramebufferTextureLayer(j.fbo, GL_COLOR_ATTACHMENT0, tex, level, layerBase + face);
    if (glCheckNamedFramebufferStatus(j.fbo, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("environment prefilter: incomplete framebuffer");
    glUniform1i(prog.uniform("u_face"), face);
    drawFullscreenTriangle();
  };

  // The map's upload. Rows go up in the order of the image (row 0 = +y at t = 0):
  // common_cubemap.glsl's equirectUv reads t = v directly. Float32: suns in real maps exceed
  // half's 65504.
  job->steps.push_back([](Job& j) {
    Stopwatch c;
    const Image& img = j.prepared.map.equirect;
    j.equirect = Texture2D(GL_RGBA32F, img.width, img.height);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(j.equirect.id(), 0, 0, 0, img.width, img.height, GL_RGBA, GL_FLOAT, img.pixels.data());
    glTextureParameteri(j.equirect.id(), GL_TEXTURE_WRAP_S, GL_REPEAT);
    j.prepared.map.equirect = Image();  // the GPU has its copy
    j.timing.uploadMs = c.lapMs();
  });
  // The source cube from the equirect map, and its mips.
  ShaderProgram* pToCube = progs.toCube;
  const int samples = job->prepared.map.equirect.width > 4 * S ? 4 : 2;
  // One step per face (the six were ~60 ms of one UI frame for a 2k map), then the mips.
  for (int face = 0; face < 6; ++face)
    job->steps.push_back([=](Job& j) {
      Stopwatch c;
      begin(j);
      ShaderProgram& toCube = *pToCube;
      glUseProgram(toCube.id());
      glUniform1i(toCube.uniform("u_samples"), samples);
      glBindTextureUnit(ET_TEX_SOURCE, j.equirect.id());
      renderFace(j, toCube, j.tex->source.id, 0, 0, S, face, 0, S);
      end();
      j.timing.cubeMs += c.lapMs();
    });
  job->steps.push_back([=](Job& j) {
    Stopwatch c;
    begin(j);
    glGenerateTextureMipmap(j.tex->source.id);
    // Brute force reads exact texels of one mip: texelFetch from the cube's faces as a 2D array.
    glGenTextures(1, &j.faces);
    glTextureView(j.faces, GL_TEXTURE_2D_ARRAY, j.tex->source.id, GL_RGBA32F, 0, GLuint(sourceMips), 0, 6);
    end();
    j.equirect = Texture2D();
    j.timing.cubeMs += c.lapMs();
  });
  // Rows [y0, y1) of a brute-force face of one target level.
  ShaderProgram* pBrute = progs.brute;
  ShaderProgram* pGrid = progs.grid;
  auto bruteFace = [=](Job& j, GLuint tex, int level, int layerBase, int size, float exponent, int sourceFace, int face,
                       int y0, int y1) {
    begin(j);
    glBindTextureUnit(ET_TEX_SOURCE, j.faces);
    glBindTextureUnit(ET_TEX_ENV_SOURCE, j.tex->source.id);
    glUseProgram(pBrute->id());
    glUniform1f(pBrute->uniform("u_exponent"), exponent);
    glUniform1f(pBrute->uniform("u_sourceSize"), float(sourceFace));
    glUniform1f(pBrute->uniform("u_sourceLod"), std::log2(float(S) / float(sourceFace)));
    renderFace(j, *pBrute, tex, level, layerBase, size, face, y0, y1);
    end();
  };
  // E_d: the cosine lobe (n = 1, normalised to 1/pi), from 32^2 source faces (2.8 deg texels: a
  // sun moves by at most 1.4 deg, which matters only near its terminator). One step per band of
  // a face.
  const int dBands = bruteBands(ET_ENV_DIFFUSE_SIZE);
  for (int face = 0; face < 6; ++face)
    for (int b = 0; b < dBands; ++b)
      job->steps.push_back([=](Job& j) {
        Stopwatch c;
        const int n = ET_ENV_DIFFUSE_SIZE;
        bruteFace(j, j.tex->diffuse.id, 0, 0, n, 1.0f, std::min(32, S), face, n * b / dBands, n * (b + 1) / dBands);
        j.timing.diffuseMs += c.lapMs();
      });
  // E_k: one step per level and face (per band of a brute-force face).
  for (int lv = 0; lv < ET_ENV_SPEC_LEVELS; ++lv) {
    const int mip = std::min(lv / ET_ENV_SPEC_LEVELS_PER_MIP, ET_ENV_SPEC_MIPS - 1);
    const int layer = lv - ET_ENV_SPEC_LEVELS_PER_MIP * mip, size = std::max(1, specSize >> mip);
    const float exponent = float(ET_ENV_K_MAX / std::exp2(0.5 * lv) / 4.0);
    const LevelPlan plan = planFor(lv);
    const int bands = plan.bruteForce ? bruteBands(size) : 1;
    for (int face = 0; face < 6; ++face)
      for (int b = 0; b < bands; ++b)
        job->steps.push_back([=](Job& j) {
          Stopwatch c;
          if (plan.bruteForce) {
            bruteFace(j, j.tex->specular.id, mip, 6 * layer, size, exponent, std::min(plan.sourceFace, S), face,
                      size * b / bands, size * (b + 1) / bands);
          } else {
            begin(j);
            glBindTextureUnit(ET_TEX_ENV_SOURCE, j.tex->source.id);
            glUseProgram(pGrid->id());
            glUniform1f(pGrid->uniform("u_exponent"), exponent);
            glUniform1f(pGrid->uniform("u_sourceSize"), float(S));
            renderFace(j, *pGrid, j.tex->specular.id, mip, 6 * layer, size, face, 0, size);
            end();
          }
          j.timing.specularMs += c.lapMs();
        });
  }
  // Store every level for the next process (raw floats: a cached environment renders bit for
  // bit alike). The readback (~30 ms for a 2k map) is GL; the file's write (~120 ms) goes to
  // `writer` when there is one.
  const std::string cacheKey = job->prepared.cacheKey;
  job->steps.push_back([=](Job& j) {
    Stopwatch c;
    auto levelTexels = [](GLuint tex, int level, int size, int faces) {
      std::vector<float> v(size_t(size) * size * faces * 4);
      glGetTextureImage(tex, level, GL_RGBA, GL_FLOAT, GLsizei(v.size() * sizeof(float)), v.data());
      return v;
    };
    auto out = std::make_shared<PrefilteredEnvironment>();
    out->sourceSize = S;
    out->specSize = specSize;
    for (int m = 0; m < sourceMips; ++m) out->source.push_back(levelTexels(j.tex->source.id, m, std::max(1, S >> m), 6));
    out->diffuse = levelTexels(j.tex->diffuse.id, 0, ET_ENV_DIFFUSE_SIZE, 6);
    for (int m = 0; m < specMips; ++m)
      out->specular.push_back(levelTexels(j.tex->specular.id, m, std::max(1, specSize >> m), 6 * ET_ENV_SPEC_LAYERS));
    j.diffuseTexels = out->diffuse;
    if (writer)
      writer->request(cacheKey, [cacheKey, out] {
        writeCachedEnvironment(cacheKey, *out);
        return true;
      });
    else
      writeCachedEnvironment(cacheKey, *out);
    j.timing.cacheMs = c.lapMs();
  });
  return job;
}

bool EnvironmentGpu::runSteps(double budgetMs) {
  if (!job_) return false;
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  auto sinceMs = [](Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); };
  try {
    // One step at least; then the next only while the budget has room for another as long as the
    // last (steps of one kind come in a row), so a call overruns its budget by little.
    double lastMs = 0.0;
    do {
      const auto s0 = Clock::now();
      job_->steps[job_->next](*job_);
      ++job_->next;
      lastMs = sinceMs(s0);  // the steps glFinish() (Stopwatch): this is their GPU time too
    } while (job_->next < job_->steps.size() &&
             (budgetMs <= 0.0 || (job_->next > job_->soloSteps && sinceMs(t0) + lastMs <= budgetMs)));
  } catch (...) {
    job_.reset();  // the previous environment stays
    glDisable(GL_SCISSOR_TEST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    throw;
  }
  if (job_->next < job_->steps.size()) return false;
  Job& j = *job_;
  diffuseTexels_ = std::move(j.diffuseTexels);
  tex_ = std::move(j.tex);
  dominant_ = j.prepared.dominant;
  sourceName_ = j.prepared.map.source;
  boundKey_ = j.prepared.key;
  timing_ = j.timing;
  ++generation_;
  job_.reset();
  return true;
}

bool EnvironmentGpu::pending() const { return job_ != nullptr || loader_->pending() || loader_->ready(); }
bool EnvironmentGpu::loading() const { return loader_->pending(); }

bool EnvironmentGpu::startLoaded() {
  std::optional<Prepared> p = loader_->take();
  if (!p) return false;
  if (!p->error.empty()) {
    error_ = p->error;  // the previous environment stays
    return false;
  }
  warning_ = nonFiniteWarning(p->key, p->map.nonFiniteTexels);
  try {
    job_ = startJob(std::move(*p), *loaderPrograms_, cacheWriter_.get());
  } catch (const std::exception& e) {
    error_ = e.what();
    return false;
  }
  return true;
}

void EnvironmentGpu::setStepBudgetMs(double ms) {
  stepBudgetMs_ = ms;
  static bool warmed = false;  // per process: Mesa keeps the compiled blit
  if (ms <= 0.0 || warmed) return;
  warmed = true;
  GLuint cube = 0;
  glCreateTextures(GL_TEXTURE_CUBE_MAP, 1, &cube);
  glTextureStorage2D(cube, 3, GL_RGBA32F, 4, 4);
  glGenerateTextureMipmap(cube);
  glFinish();
  glDeleteTextures(1, &cube);
}

bool EnvironmentGpu::advance() {
  // A job just started (its textures' storage, ~35 ms for a 2k map on llvmpipe) takes its
  // steps from the next call on, so the two never add up in one UI frame.
  try {
    if (!job_) return startLoaded() && stepBudgetMs_ <= 0.0 && runSteps(0.0);
    return runSteps(valid() ? stepBudgetMs_ : 0.0);
  } catch (const std::exception& e) {
    error_ = e.what();  // the previous environment stays
    return false;
  }
}

bool EnvironmentGpu::finish() {
  if (!pending()) return false;
  loader_->wait();
  // All remaining steps at once; the budget comes back however advance() ends.
  struct Restore {
    double& budget;
    double kept;
    ~Restore() { budget = kept; }
  } restore{stepBudgetMs_, stepBudgetMs_};
  stepBudgetMs_ = 0.0;
  advance();
  return true;
}

void EnvironmentGpu::update(ShaderLibrary& shaders, const Look& look) {
  if (!look.b(P::env_enabled)) return;
  const std::string key = environmentKey(look);
  // The same request: nothing to do (a prefilter in steps goes on only through advance(), so a
  // caller that renders several times a frame does not spend the budget several times).
  if (valid() && hasRequest_ && key == requested_) return;
  requested_ = key;
  hasRequest_ = true;
  error_.clear();
  warning_.clear();
  job_.reset();       // a newer request replaces a pending one: its result is never shown
  loader_->cancel();  // (a load in flight ends on its thread, dropped)
  if (valid() && key == boundKey_) return;  // back to the map shown
  try {
    const Programs progs = prefilterPrograms(shaders);
    std::string context = cacheContext(shaders, progs);
    if (valid() && stepBudgetMs_ > 0.0) {  // the editor: the load on the worker, frames go on
      loaderPrograms_ = std::make_unique<Programs>(progs);
      loader_->request(key, [mapLoader = mapLoader_, look, key, context = std::move(context)] {
        try {
          return prepare(key, mapLoader(look), context);
        } catch (const std::exception& e) {  // a result, so pending() covers it until advance() reports it
          Prepared failed;
          failed.key = key;
          failed.error = e.what();
          return failed;
        }
      });
      return;
    }
    Prepared p = prepare(key, mapLoader_(look), context);
    warning_ = nonFiniteWarning(key, p.map.nonFiniteTexels);
    job_ = startJob(std::move(p), progs, nullptr);
    runSteps(0.0);  // the first environment is made whole: nothing to show before
  } catch (const std::exception& e) {
    error_ = e.what();
    if (!valid()) upload(shaders, makeStudioEnvironment());
  }
}

glm::vec3 EnvironmentGpu::diffuseAt(const glm::vec3& dirIn, const Look& look) const {
  if (!tex_ || !look.b(P::env_enabled) || diffuseTexels_.empty()) return glm::vec3(0.0f);
  const glm::dvec3 d = worldToEnvironment(glm::normalize(glm::dvec3(dirIn)), look.f(P::env_rotation));
  // Face and face coordinates of d: OpenGL 4.5 spec, table 8.19.
  const glm::dvec3 a = glm::abs(d);
  int face;
  double sc, tc, ma;
  if (a.x >= a.y && a.x >= a.z) { face = d.x > 0 ? 0 : 1; ma = a.x; sc = d.x > 0 ? -d.z : d.z; tc = -d.y; }
  else if (a.y >= a.z) { face = d.y > 0 ? 2 : 3; ma = a.y; sc = d.x; tc = d.y > 0 ? d.z : -d.z; }
  else { face = d.z > 0 ? 4 : 5; ma = a.z; sc = d.z > 0 ? d.x : -d.x; tc = -d.y; }
  const int n = ET_ENV_DIFFUSE_SIZE;
  const int x = std::clamp(int((sc / ma + 1.0) * 0.5 * n), 0, n - 1);
  const int y = std::clamp(int((tc / ma + 1.0) * 0.5 * n), 0, n - 1);
  const float* px = &diffuseTexels_[((size_t(face) * n + y) * n + x) * 4];
  return glm::vec3(px[0], px[1], px[2]) * std::exp2(look.f(P::env_intensity));
}

glm::vec3 EnvironmentGpu::dominantDirection(const Look& look) const {
  return glm::vec3(environmentToWorld(dominant_.direction, look.f(P::env_rotation)));
}

void EnvironmentGpu::bind(ShaderProgram&) const {
  if (!tex_) return;
  glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
  glBindTextureUnit(ET_TEX_ENV_DIFFUSE, tex_->diffuse.id);
  glBindTextureUnit(ET_TEX_ENV_SPECULAR, tex_->specular.id);
  glBindTextureUnit(ET_TEX_ENV_SOURCE, tex_->source.id);
}

}  // namespace eyetooth
