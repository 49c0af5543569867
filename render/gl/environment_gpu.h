// The environment on the GPU: the unfiltered cube converted from the equirect map, the
// diffuse convolution E_d and the chain of specular convolutions E_k, all prefiltered
// once per map by fragment shaders (shaders/env_*.frag). Any material program reads them
// through shaders/common_env.glsl after bind(). Lobes, sizes, limits: docs/ENVIRONMENT.md.
#pragma once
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
  void requestReload() { requested_.clear(); hasRequest_ = false; }
  // Prefilter in steps (the editor, issue 14): with a budget > 0, update() starts a new map's
  // prefilter and runs about this many ms of it (one cube face of one level at least), each
  // advance() call the next ones, while the previous environment stays bound; 0 (default): all
  // at once (CLI, tests, exports).
  // The first environment is always made whole. The disk cache's hits load in one step.
  void setStepBudgetMs(double ms) { stepBudgetMs_ = ms; }
  // A prefilter in steps is under way (its environment is not shown yet).
  bool pending() const { return job_ != nullptr; }
  // Counts the environments bound so far: it changes whenever new textures replace the old
  // ones, through whichever call finished them (render again when it differs from a frame's).
  unsigned generation() const { return generation_; }
  // Runs the pending prefilter's next steps within the budget; true when it just finished (the
  // new environment is bound from now on: render again).
  bool advance();
  // Runs the pending prefilter to its end (a screenshot must show the current look); true when
  // one was pending.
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
  std::unique_ptr<Job> startJob(ShaderLibrary& shaders, const EnvironmentMap& map);
  bool runSteps(double budgetMs);  // true when the job finished and its textures are bound
  std::unique_ptr<Textures> tex_;
  std::unique_ptr<Job> job_;
  double stepBudgetMs_ = 0.0;
  unsigned generation_ = 0;
  std::string sourceName_;
  EnvironmentTiming timing_;
  std::vector<float> diffuseTexels_;
  DominantLight dominant_;  // RGBA, 6 faces of ET_ENV_DIFFUSE_SIZE^2
  std::string requested_, error_, warning_;
  bool hasRequest_ = false;
};

}  // namespace eyetooth
