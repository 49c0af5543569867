// Shadow pass: the depth of the scene's shadow casters seen from each shadowed light
// (lightN.shadow, layer N of one 2D-array map) and from the environment's dominant light
// (its own, coarser map), through the frusta of render/core/shadow_view.h fitted to the
// scene's bounds. Inputs: scene (casters, bounds), look (lights, shadow.*), environment
// (its dominant direction; may be null). Output: ShadowMaps, which the surface pass binds
// for every material program; shaders/common_shadow.glsl filters them. docs/SHADOWS.md.
// The maps are redrawn only when what they show changes (the views, the casters' meshes and
// transforms, the lashes' opacity and maps, the resolution, the programs): a camera move or
// a material edit reuses them.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "render/core/shadow_view.h"
#include "render/gl/gl.h"
#include "shaders/common_constants.h"

namespace eyetooth {

struct Scene;
class EnvironmentGpu;
class Look;
class ShaderLibrary;
class ShaderProgram;

class ShadowMaps {
public:
  ShadowMaps();
  ~ShadowMaps();
  ShadowMaps(const ShadowMaps&) = delete;
  ShadowMaps& operator=(const ShadowMaps&) = delete;

  // (Re)allocates the maps: `lights` texels square for the lights (`layers` of them: light i
  // draws into layer i), `env` for the environment.
  // True when it (re)allocated storage.
  bool ensure(int lights, int env, int layers);
  // Binds the maps to ET_TEX_SHADOW* and sets common_shadow.glsl's uniforms on `program`
  // (maps without a view are off there; all off when nothing was rendered).
  void bind(ShaderProgram& program) const;
  // Bit i set when map i is in use (views[i]): the material programs' ET_SHADOW_MAPS_ON
  // (common_shadow.glsl), so they read only these maps.
  int activeMask() const;

  // What the last pass rendered: a view per map (nullopt: unshadowed), and the
  // environment's dominant direction (world).
  std::array<std::optional<ShadowView>, ET_SHADOW_MAPS> views;
  glm::vec3 envDominant{0.0f, 1.0f, 0.0f};
  int lightResolution() const { return lightRes_; }
  int envResolution() const { return envRes_; }
  GLuint lightTexture() const { return lights_; }
  GLuint envTexture() const { return env_; }
  GLuint framebuffer() const { return fbo_; }
  // What the maps hold (runShadowPass compares it; "" = nothing valid), and how many
  // frames redrew them (tests and the bench check that a camera move does not).
  std::string contents;
  int redraws = 0;
  // A redraw in steps (runShadowPass's triangle budget): what the maps will hold, and where the
  // drawing stands (map, caster, triangle); `drawing` false when no redraw is under way.
  std::string pendingContents;
  bool drawing = false;
  int cursorMap = 0;
  size_t cursorCaster = 0, cursorTriangle = 0;

private:
  GLuint lights_ = 0, env_ = 0, fbo_ = 0, compareSampler_ = 0, depthSampler_ = 0;
  int lightRes_ = 0, envRes_ = 0, lightLayers_ = 0;
};

// The defines of a program that reads the maps (common_shadow.glsl): one variant per set of maps
// in use (ET_SHADOW_MAPS_ON, `maps` null: none) and per shadow.quality (ET_SHADOW_FAST).
std::vector<std::string> shadowProgramDefines(const ShadowMaps* maps, const Look& look);

// Sets every map of common_shadow.glsl off on `program`, for a scene without shadow maps: a
// program keeps its uniforms, so it would otherwise shadow with the last scene's maps.
void bindNoShadows(ShaderProgram& program);

// True when the maps show the scene (already, or drawn now). `trianglesPerCall` > 0: a redraw
// draws at most about that many triangles per call and returns false until it is complete (the
// editor's refined frame: a 500k-triangle head's two maps took 186 ms in one UI frame); the
// maps then equal a redraw in one call. A call whose scene or look changed starts over.
// `allocateApart`: a call that (re)allocates the maps' storage returns false before drawing
// (the editor: a new view's 2048² maps are ~20 ms of zero-fill on llvmpipe, apart from the draw).
bool runShadowPass(ShaderLibrary& shaders, const Scene& scene, const Look& look, const EnvironmentGpu* env,
                   ShadowMaps& maps, size_t trianglesPerCall = 0, bool allocateApart = false);

}  // namespace eyetooth
