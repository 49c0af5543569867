// The environment on the GPU: the unfiltered cube converted from the equirect map, the
// diffuse convolution E_d and the chain of specular convolutions E_k, all prefiltered
// once per map by fragment shaders (shaders/env_*.frag). Any material program reads them
// through shaders/common_env.glsl after bind(). Lobes, sizes, limits: docs/ENVIRONMENT.md.
#pragma once
#include <functional>
#include <glm/vec3.hpp>
#include <memory>
#include <string>
#include <vector>

#include "render/core/environment.h"
#include "render/gl/gl.h"

namespace eyetooth {

class Look;
class ShaderLibrary;
class ShaderProgram;
template <class T> class BackgroundJob;

struct EnvironmentTiming {
  double uploadMs = 0;    // equirect texture upload
  double cubeMs = 0;      // equirect -> cube, mips
  double diffuseMs = 0;   // E_d
  double specularMs = 0;  // the E_k chain
  double cacheMs = 0;     // reading the disk cache (a hit), or reading back and writing it (a miss)
  bool fromCache = false; // the levels came from the disk cache (cube, diffuse, specular are 0 then)
  double totalMs() const { return uploadMs + cubeMs + diffuseMs + specularMs + cacheMs; }
};

class EnvironmentGpu {
public:
  // Follows the look: when env.enabled is on and env.path differs from the last request,
  // loads it ("" = the built-in studio) and prefilters it. A failed load sets error() and
  // keeps the previous environment in use (the studio when there was none); the same path
  // is not retried until it changes or requestReload() is called.
  void update(ShaderLibrary& shaders, const Look& look);
  void requestReload() { requested_.clear(); boundKey_.clear(); hasRequest_ = false; }
  // Prefilter in steps (the editor, issue 14): with a budget > 0 and an environment already
  // bound, update() hands the new map's load to a worker thread (the file's decode, its dominant
  // light, the disk cache's read: ~200 ms for an EXR) and returns; advance() then starts the
  // prefilter once the map is loaded and runs about this many ms of it per call (one cube face of
  // one level at least), while the previous environment stays bound. 0 (default): all at once,
  // on the calling thread (CLI, tests, exports).
  // The first environment is always made whole. The disk cache's hits load in one step after
  // the textures' storage (two steps). A job's start is a call of its own.
  // A request for the map already bound drops a pending one.
  // A budget > 0 also generates the mips of a tiny float cube once, now: llvmpipe compiles its
  // mipmap blit per format on first use (~50-70 ms), which would otherwise fall in the UI frame of
  // the first uncached map's mips.
  void setStepBudgetMs(double ms);
  // A new map is loading or prefiltering in steps (it is not shown yet).
  bool pending() const;
  // The new map is still being read on the worker (part of pending()).
  bool loading() const;
  // Where maps come from: loadLookEnvironment (render/core/environment.h) unless set. It runs on
  // the worker in steps; a test replaces it to hold a load back and look at the frames meanwhile.
  using MapLoader = std::function<EnvironmentMap(const Look&)>;
  void setMapLoader(MapLoader loader) { mapLoader_ = std::move(loader); }
  // Counts the environments bound so far: it changes whenever new textures replace the old
  // ones, through whichever call finished them (render again when it differs from a frame's).
  unsigned generation() const { return generation_; }
  // Runs the pending prefilter's next steps within the budget; true when it just finished (the
  // new environment is bound from now on: render again).
  bool advance();
  // Waits for a loading map and runs the pending prefilter to its end (a screenshot must show
  // the current look); true when one was pending.
  bool finish();
  // The last load's failure (one line naming the file), or "".
  const std::string& error() const { return error_; }
  // The last load's warning (NaN/Inf texels replaced), or "".
  const std::string& warning() const { return warning_; }

  EnvironmentGpu();
  ~EnvironmentGpu();
  EnvironmentGpu(const EnvironmentGpu&) = delete;
  EnvironmentGpu& operator=(const EnvironmentGpu&) = delete;

  // Converts and prefilters `map`, or reads its levels from the disk cache
  // (render/core/environment_cache.h) when an earlier run stored them. The previous textures are replaced only when every
  // step succeeded (a shader error throws std::runtime_error and keeps them).
  void upload(ShaderLibrary& shaders, const EnvironmentMap& map);
  bool valid() const;
  // Binds the textures to the ET_TEX_ENV_* units (the samplers in common_env.glsl have
  // layout bindings, so this works for any program that includes it).
  void bind(ShaderProgram& program) const;

  // E_d in world direction `dir` for `look` (env.rotation, 2^env.intensity; 0 when
  // env.enabled is off), from a CPU copy of the prefiltered E_d cube (nearest texel): for
  // CPU-side consumers such as the pupil's adapting light.
  glm::vec3 diffuseAt(const glm::vec3& dir, const Look& look) const;

  // The loaded map's dominant light (render/core/environment.h): its world direction under
  // env.rotation, and how directional the map is (0 uniform .. 1 a point).
  glm::vec3 dominantDirection(const Look& look) const;
  double directionality() const { return dominant_.directionality; }

  const std::string& sourceName() const { return sourceName_; }
  int sourceFaceSize() const;
  // Time of the last upload(), measured with glFinish() around each step.
  const EnvironmentTiming& timing() const { return timing_; }

private:
  struct Textures;
  struct Job;
  struct Prepared;
  struct Programs;
  // `writer`: where the disk cache's entry is written on a miss (null: inline, before the job ends).
  std::unique_ptr<Job> startJob(Prepared prepared, const Programs& programs, BackgroundJob<bool>* writer);
  // The prefilter's programs, and what the disk cache's key holds besides the map (the device
  // and those programs' sources); GL thread.
  static Programs prefilterPrograms(ShaderLibrary& shaders);
  static std::string cacheContext(ShaderLibrary& shaders, const Programs& programs);
  // The CPU half of a new environment, on any thread (no GL).
  static Prepared prepare(std::string key, EnvironmentMap map, const std::string& context);
  bool startLoaded();              // a map the worker loaded becomes job_; true when it did
  bool runSteps(double budgetMs);  // true when the job finished and its textures are bound
  std::unique_ptr<Textures> tex_;
  std::unique_ptr<Job> job_;
  std::unique_ptr<BackgroundJob<Prepared>> loader_;
  std::unique_ptr<Programs> loaderPrograms_;  // the programs the loading map's prefilter uses
  // Writes a stepped prefilter's disk cache entry (~120 ms for a 2k map) off the UI thread; its
  // destructor waits for the writes.
  std::unique_ptr<BackgroundJob<bool>> cacheWriter_;
  MapLoader mapLoader_;
  double stepBudgetMs_ = 0.0;
  unsigned generation_ = 0;
  std::string sourceName_;
  EnvironmentTiming timing_;
  std::vector<float> diffuseTexels_;  // RGBA, 6 faces of ET_ENV_DIFFUSE_SIZE^2
  DominantLight dominant_;
  std::string requested_, error_, warning_;
  std::string boundKey_;  // environmentKey() of the bound map
  bool hasRequest_ = false;
};

}  // namespace eyetooth
