#include "render/gl/environment_gpu.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <stdexcept>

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


bool EnvironmentGpu::valid() const { return tex_ != nullptr; }
int EnvironmentGpu::sourceFaceSize() const { return tex_ ? tex_->sourceSize : 0; }

// A prefilter in steps (EnvironmentGpu::setStepBudgetMs): the new textures, the state the steps
// share, and the steps themselves in order. Each step sets all the GL state it uses, so the
// renderer may draw frames with the previous environment between two steps.
struct EnvironmentGpu::Job {
  std::unique_ptr<Textures> tex;
  Texture2D equirect;  // the map (not made on a cache hit)
  GLuint faces = 0;    // the source cube's faces as a 2D array (brute-force reads)
  GLuint fbo = 0;
  EnvironmentTiming timing;
  std::vector<float> diffuseTexels;
  DominantLight dominant;
  std::string sourceName;
  std::vector<std::function<void(Job&)>> steps;
  size_t next = 0;
  ~Job() {
    if (faces) glDeleteTextures(1, &faces);
    if (fbo) glDeleteFramebuffers(1, &fbo);
  }
};

EnvironmentGpu::EnvironmentGpu() = default;
EnvironmentGpu::~EnvironmentGpu() = default;

void EnvironmentGpu::upload(ShaderLibrary& shaders, const EnvironmentMap& map) {
  job_ = startJob(shaders, map);
  runSteps(0.0);
}

std::unique_ptr<EnvironmentGpu::Job> EnvironmentGpu::startJob(ShaderLibrary& shaders, const EnvironmentMap& map) {
  const Image& img = map.equirect;
  if (img.width < 1 || img.height < 1 || img.channels != 4)
    throw std::runtime_error("'" + map.source + "': environment image is empty");
  // Build every program first: a shader error leaves the current environment untouched.
  ShaderProgram& toCube = shaders.get({"post_fullscreen.vert", "env_equirect_to_cube.frag", {}});
  ShaderProgram& brute = shaders.get({"post_fullscreen.vert", "env_prefilter.frag", {"ET_PREFILTER_BRUTE_FORCE"}});
  ShaderProgram& grid = shaders.get({"post_fullscreen.vert", "env_prefilter.frag", {}});

  auto job = std::make_unique<Job>();
  job->tex = std::make_unique<Textures>();
  job->dominant = dominantLight(map);
  job->sourceName = map.source;
  Textures& t = *job->tex;
  t.sourceSize = sourceSizeFor(img.width);
  const int S = t.sourceSize;
  // The chain's mip 0 needs no more texels than the source has (maps up to 256 wide: 64^2).
  const int specSize = std::min(ET_ENV_SPEC_SIZE, S);
  static_assert(ET_ENV_SPEC_LAYERS == ET_ENV_SPEC_LEVELS - ET_ENV_SPEC_LEVELS_PER_MIP * (ET_ENV_SPEC_MIPS - 1));
  const int specMips = ET_ENV_SPEC_MIPS, sourceMips = mipCount(S);

  // The disk cache (render/core/environment_cache.h): the prefilter's output depends on the
  // map, these programs' sources and the device.
  const GlInfo device = queryGlInfo();
  std::string context = device.renderer + "|" + device.version;
  for (ShaderProgram* prog : {&toCube, &brute, &grid})
    for (const std::string& f : prog->files()) context += "|" + f + "\n" + shaders.sources().read(f).value_or("");
  const std::string cacheKey = environmentCacheKey(map, context);
  auto cached = std::make_shared<PrefilteredEnvironment>();
  const bool hit = readCachedEnvironment(cacheKey, *cached) && cached->sourceSize == S && cached->specSize == specSize &&
                   int(cached->source.size()) == sourceMips && int(cached->specular.size()) == specMips;

  Stopwatch clock;
  // Rows go up in the order of the image (row 0 = +y at t = 0): common_cubemap.glsl's
  // equirectUv reads t = v directly. Float32: suns in real maps exceed half's 65504.
  if (!hit) {
    job->equirect = Texture2D(GL_RGBA32F, img.width, img.height);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(job->equirect.id(), 0, 0, 0, img.width, img.height, GL_RGBA, GL_FLOAT, img.pixels.data());
    glTextureParameteri(job->equirect.id(), GL_TEXTURE_WRAP_S, GL_REPEAT);
    job->timing.uploadMs = clock.lapMs();
  }

  glTextureStorage2D(t.source.id, mipCount(S), GL_RGBA32F, S, S);
  glTextureParameteri(t.source.id, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTextureParameteri(t.source.id, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureStorage2D(t.diffuse.id, 1, GL_RGBA32F, ET_ENV_DIFFUSE_SIZE, ET_ENV_DIFFUSE_SIZE);
  glTextureParameteri(t.diffuse.id, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(t.diffuse.id, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureStorage3D(t.specular.id, specMips, GL_RGBA32F, specSize, specSize, 6 * ET_ENV_SPEC_LAYERS);
  glTextureParameteri(t.specular.id, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
  glTextureParameteri(t.specular.id, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(t.specular.id, GL_TEXTURE_MAX_LEVEL, specMips - 1);

  if (hit) {
    job->steps.push_back([=](Job& j) {
      Stopwatch c;
      for (int m = 0; m < sourceMips; ++m) {
        const int size = std::max(1, S >> m);
        glTextureSubImage3D(j.tex->source.id, m, 0, 0, 0, size, size, 6, GL_RGBA, GL_FLOAT, cached->source[size_t(m)].data());
      }
      glTextureSubImage3D(j.tex->diffuse.id, 0, 0, 0, 0, ET_ENV_DIFFUSE_SIZE, ET_ENV_DIFFUSE_SIZE, 6, GL_RGBA, GL_FLOAT,
                          cached->diffuse.data());
      for (int m = 0; m < specMips; ++m) {
        const int size = std::max(1, specSize >> m);
        glTextureSubImage3D(j.tex->specular.id, m, 0, 0, 0, size, size, 6 * ET_ENV_SPEC_LAYERS, GL_RGBA, GL_FLOAT,
                            cached->specular[size_t(m)].data());
      }
      j.diffuseTexels = std::move(cached->diffuse);
      j.timing.cacheMs = c.lapMs();
      j.timing.fromCache = true;
    });
    return job;
  }

  glCreateFramebuffers(1, &job->fbo);
  // The GL state every step starts from: no depth, culling or blending, seamless cube filtering,
  // the step's framebuffer.
  auto begin = [](Job& j) {
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    glBindFramebuffer(GL_FRAMEBUFFER, j.fbo);
  };
  auto end = [] { glBindFramebuffer(GL_FRAMEBUFFER, 0); };
  // One cube face of `tex` (level, layer base) with `prog` (its uniforms set by the caller).
  auto renderFace = [](Job& j, ShaderProgram& prog, GLuint tex, int level, int layerBase, int size, int face) {
    glUniform1f(prog.uniform("u_size"), float(size));
    glViewport(0, 0, size, size);
    glNamedFramebufferTextureLayer(j.fbo, GL_COLOR_ATTACHMENT0, tex, level, layerBase + face);
    if (glCheckNamedFramebufferStatus(j.fbo, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("environment prefilter: incomplete framebuffer");
    glUniform1i(prog.uniform("u_face"), face);
    drawFullscreenTriangle();
  };

  // The source cube from the equirect map, and its mips.
  ShaderProgram* pToCube = &toCube;
  const int samples = img.width > 4 * S ? 4 : 2;
  job->steps.push_back([=](Job& j) {
    Stopwatch c;
    begin(j);
    glUseProgram(pToCube->id());
    glUniform1i(pToCube->uniform("u_samples"), samples);
    glBindTextureUnit(ET_TEX_SOURCE, j.equirect.id());
    for (int face = 0; face < 6; ++face) renderFace(j, *pToCube, j.tex->source.id, 0, 0, S, face);
    glGenerateTextureMipmap(j.tex->source.id);
    // Brute force reads exact texels of one mip: texelFetch from the cube's faces as a 2D array.
    glGenTextures(1, &j.faces);
    glTextureView(j.faces, GL_TEXTURE_2D_ARRAY, j.tex->source.id, GL_RGBA32F, 0, GLuint(mipCount(S)), 0, 6);
    end();
    j.equirect = Texture2D();
    j.timing.cubeMs += c.lapMs();
  });
  // A brute-force face, or a grid-quadrature face, of one target level.
  ShaderProgram* pBrute = &brute;
  ShaderProgram* pGrid = &grid;
  auto bruteFace = [=](Job& j, GLuint tex, int level, int layerBase, int size, float exponent, int sourceFace, int face) {
    begin(j);
    glBindTextureUnit(ET_TEX_SOURCE, j.faces);
    glBindTextureUnit(ET_TEX_ENV_SOURCE, j.tex->source.id);
    glUseProgram(pBrute->id());
    glUniform1f(pBrute->uniform("u_exponent"), exponent);
    glUniform1f(pBrute->uniform("u_sourceSize"), float(sourceFace));
    glUniform1f(pBrute->uniform("u_sourceLod"), std::log2(float(S) / float(sourceFace)));
    renderFace(j, *pBrute, tex, level, layerBase, size, face);
    end();
  };
  // E_d: the cosine lobe (n = 1, normalised to 1/pi), from 32^2 source faces (2.8 deg texels: a
  // sun moves by at most 1.4 deg, which matters only near its terminator). One step per face.
  for (int face = 0; face < 6; ++face)
    job->steps.push_back([=](Job& j) {
      Stopwatch c;
      bruteFace(j, j.tex->diffuse.id, 0, 0, ET_ENV_DIFFUSE_SIZE, 1.0f, std::min(32, S), face);
      j.timing.diffuseMs += c.lapMs();
    });
  // E_k: one step per level and face.
  for (int lv = 0; lv < ET_ENV_SPEC_LEVELS; ++lv) {
    const int mip = std::min(lv / ET_ENV_SPEC_LEVELS_PER_MIP, ET_ENV_SPEC_MIPS - 1);
    const int layer = lv - ET_ENV_SPEC_LEVELS_PER_MIP * mip, size = std::max(1, specSize >> mip);
    const float exponent = float(ET_ENV_K_MAX / std::exp2(0.5 * lv) / 4.0);
    const LevelPlan plan = planFor(lv);
    for (int face = 0; face < 6; ++face)
      job->steps.push_back([=](Job& j) {
        Stopwatch c;
        if (plan.bruteForce) {
          bruteFace(j, j.tex->specular.id, mip, 6 * layer, size, exponent, std::min(plan.sourceFace, S), face);
        } else {
          begin(j);
          glBindTextureUnit(ET_TEX_ENV_SOURCE, j.tex->source.id);
          glUseProgram(pGrid->id());
          glUniform1f(pGrid->uniform("u_exponent"), exponent);
          glUniform1f(pGrid->uniform("u_sourceSize"), float(S));
          renderFace(j, *pGrid, j.tex->specular.id, mip, 6 * layer, size, face);
          end();
        }
        j.timing.specularMs += c.lapMs();
      });
  }
  // Store every level for the next process (raw floats: a cached environment renders bit for bit alike).
  job->steps.push_back([=](Job& j) {
    Stopwatch c;
    auto levelTexels = [](GLuint tex, int level, int size, int faces) {
      std::vector<float> v(size_t(size) * size * faces * 4);
      glGetTextureImage(tex, level, GL_RGBA, GL_FLOAT, GLsizei(v.size() * sizeof(float)), v.data());
      return v;
    };
    PrefilteredEnvironment out;
    out.sourceSize = S;
    out.specSize = specSize;
    for (int m = 0; m < sourceMips; ++m) out.source.push_back(levelTexels(j.tex->source.id, m, std::max(1, S >> m), 6));
    out.diffuse = levelTexels(j.tex->diffuse.id, 0, ET_ENV_DIFFUSE_SIZE, 6);
    for (int m = 0; m < specMips; ++m)
      out.specular.push_back(levelTexels(j.tex->specular.id, m, std::max(1, specSize >> m), 6 * ET_ENV_SPEC_LAYERS));
    writeCachedEnvironment(cacheKey, out);
    j.diffuseTexels = std::move(out.diffuse);
    j.timing.cacheMs = c.lapMs();
  });
  return job;
}

bool EnvironmentGpu::runSteps(double budgetMs) {
  if (!job_) return false;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    do {
      job_->steps[job_->next](*job_);
      ++job_->next;
    } while (job_->next < job_->steps.size() &&
             (budgetMs <= 0.0 ||
              std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() < budgetMs));
  } catch (...) {
    job_.reset();  // the previous environment stays
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    throw;
  }
  if (job_->next < job_->steps.size()) return false;
  Job& j = *job_;
  diffuseTexels_ = std::move(j.diffuseTexels);
  tex_ = std::move(j.tex);
  dominant_ = j.dominant;
  sourceName_ = j.sourceName;
  timing_ = j.timing;
  ++generation_;
  job_.reset();
  return true;
}

bool EnvironmentGpu::advance() {
  if (!job_) return false;
  try {
    return runSteps(valid() ? stepBudgetMs_ : 0.0);
  } catch (const std::exception& e) {
    error_ = e.what();  // the previous environment stays
    return false;
  }
}

bool EnvironmentGpu::finish() {
  if (!job_) return false;
  const double budget = stepBudgetMs_;
  stepBudgetMs_ = 0.0;
  advance();
  stepBudgetMs_ = budget;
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
  job_.reset();  // a newer request replaces a pending one: its result is never shown
  try {
    const EnvironmentMap map = loadLookEnvironment(look);
    if (map.nonFiniteTexels)
      warning_ = "'" + key + "': " + std::to_string(map.nonFiniteTexels) + " NaN/Inf values replaced by 0";
    job_ = startJob(shaders, map);
    runSteps(valid() ? stepBudgetMs_ : 0.0);  // the first environment is made whole: nothing to show before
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
