// Environment maps on the CPU: loading equirectangular HDR/EXR files, the built-in
// procedural studio, and the equirect <-> direction convention that
// shaders/common_env.glsl repeats. GPU side: render/gl/environment_gpu.h.
//
// Convention (docs/ENVIRONMENT.md): +y up; u = 0.5 + atan2(x, -z) / 2pi, v = acos(y) / pi,
// image row 0 (v = 0) is straight up, the image centre is the direction -z (what a camera
// at +z looking at the origin sees behind the subject).
#pragma once
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "render/core/image.h"

namespace eyetooth {

class Look;

// Largest accepted map: 8192x4096 (32 Mpx; 512 MiB as float RGBA on the CPU and the GPU).
// Larger files are refused before their pixels are read.
constexpr int kMaxEnvWidth = 8192;
constexpr int kMaxEnvHeight = 4096;

struct EnvironmentMap {
  Image equirect;               // linear radiance, RGBA float (alpha 1), row 0 = +y
  std::string source;           // the file, or "<studio>"
  size_t nonFiniteTexels = 0;   // NaN/Inf texels replaced by 0 when loading
  size_t negativeValues = 0;    // negative channel values (lossy compression) clamped to 0
};

// The extensions env.path accepts (".exr", ".hdr"), and why `path` is not one of them ("" when
// it is). Preset validation, --set, the editor's file dialog and drop, and the loader all
// use these, so they accept exactly the same files.
const std::vector<std::string>& environmentExtensions();
std::string environmentPathError(const std::string& path);

// Reads an equirectangular .exr or .hdr (2:1 expected, any size 1x1..kMaxEnvWidth x
// kMaxEnvHeight). NaN/Inf texels become 0, negative values 0; both are counted.
// Throws std::runtime_error with a one-line message naming the file.
EnvironmentMap loadEnvironmentMap(const std::string& path);

// The built-in default (env.path empty): a dark grey gradient (floor darker than the
// ceiling) with three soft rectangular area lights - a key above right in front of the
// subject, a dimmer fill on the left and a rim light behind. Deterministic; width x width/2.
EnvironmentMap makeStudioEnvironment(int width = 256);

// The built-in outdoor sky (env.builtin = sky): a blue zenith over a bright horizon, a
// dark ground lit by sun and sky, and a soft glow round the sun at azimuth 40 deg to the
// subject's left of the camera (+x), elevation 40 deg (kSkySunDirection); the sun itself is
// not in the map: a directional light0 gives its sharp light and shadows (presets/head-outdoor.json).
EnvironmentMap makeSkyEnvironment(int width = 256);
extern const glm::dvec3 kSkySunDirection;

// The environment a look asks for: env.path (resolved against the preset's folder) or,
// when empty, the built-in env.builtin. Throws like loadEnvironmentMap. environmentKey()
// names it: equal keys, the same map.
EnvironmentMap loadLookEnvironment(const Look& look);
std::string environmentKey(const Look& look);

// Unit direction of equirect coordinates (u, v) in [0,1]^2, and back.
glm::dvec3 equirectDirection(double u, double v);
glm::dvec2 equirectUv(const glm::dvec3& dir);

// Direction `dir` in the environment's own frame when the environment is turned by
// `rotationDeg` about +y (env.rotation): the inverse rotation applied to dir.
glm::dvec3 worldToEnvironment(const glm::dvec3& dir, double rotationDeg);
// The inverse: a direction of the environment's frame in the world.
glm::dvec3 environmentToWorld(const glm::dvec3& dir, double rotationDeg);

// The environment's dominant light (its shadow: docs/SHADOWS.md): the direction the most
// flux comes from through a lobe of about 15 deg (a key light, the sun), refined to the
// flux-weighted mean within 25 deg of it (environment frame), and its directionality: the
// share of the map's flux arriving from within those 25 deg (0 uniform .. 1 a single light).
struct DominantLight {
  glm::dvec3 direction{0.0, 1.0, 0.0};
  double directionality = 0.0;
};
DominantLight dominantLight(const EnvironmentMap& map);

}  // namespace eyetooth
