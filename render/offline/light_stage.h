// The Virtual Light Stage (spec section 2; Ma et al. 2007): a part rendered offline, in its own
// texture space, under the light stage's four spherical illumination conditions — gradients
// P_i(w) = (w_i + 1) / 2 along x, y, z and the uniform P_c(w) = 1 — with occlusion,
// interreflection and subsurface scattering, and the hybrid normals computed from those
// images as from photographs: per colour channel n = normalize(2 I_i / I_c - 1).
//
// Method (docs/VIRTUAL_LIGHT_STAGE.md):
//  1. every covered texel (render/offline/uv_raster.h) gathers its irradiance under the four
//     conditions at once: cosine-weighted paths from the (detail-bumped) surface that bounce off
//     Lambertian surroundings (albedo per part) and escape to the stage's sphere at direction w;
//     2 I_i - I_c is linear in P, so one path adds its throughput times w to the "vector
//     irradiance" and its throughput to the uniform term;
//  2. subsurface scattering: each texel's exitant light is the irradiance of the texels around it
//     weighted by Christensen & Burley's normalized diffusion profile per channel, from the
//     tissue's measured sigma_a, sigma_s' (render/offline/media.h) — a diffusion profile gathered
//     over surface samples (Jensen & Buhler 2002 style), here the texels themselves;
//  3. diffuse normals per channel from the gathered vector irradiance; the specular normal from
//     the geometry plus the procedural detail height (pores, fine wrinkles); the uniform image.
// Deterministic for a seed: every texel's random numbers derive from (seed, part, texel), and
// threads only choose which rows they compute.
#pragma once
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

#include "render/core/image.h"
#include "render/offline/media.h"
#include "render/offline/ray_scene.h"
#include "render/offline/uv_raster.h"

namespace eyetooth {

class Look;

// Bake parameters: the look's bake.* group (look_params.inc) plus run-time choices.
struct LightStageSettings {
  int size = 1024;               // texels (square)
  int samples = 64;              // paths per texel: the quality knob
  uint32_t seed = 1;
  int bounces = 2;               // interreflections before a path ends (0: occlusion only)
  double scattering = 1.0;       // scale of the tissues' diffusion profiles (0: no subsurface)
  double detailScaleMm = 0.45;   // pore spacing of the skin's detail height, mm (applied when >= 3 texels)
  double detailStrength = 1.0;   // slope of the detail (0: none)
  int gutter = 8;                // texels of dilation around every UV island
  int threads = 0;               // 0: all cores
  int threadCount() const;       // threads, or the machine's cores
  static LightStageSettings fromLook(const Look& look);
};

struct LightStageMaps {
  std::string part;
  ShadingModel model = ShadingModel::Generic;
  int size = 0;
  // Tangent-space unit normals encoded as c = 0.5 + 0.5 n (RGB), as the renderer's
  // normal_diffuse_r/g/b and normal_specular slots decode them (common_hybrid_normals.glsl).
  Image normalDiffuse[3];
  Image normalSpecular;
  // The uniform condition's image: radiance under a white sphere of radiance 1 (an unoccluded
  // surface shows its albedo); linear RGB.
  Image uniform;
  // Eye parts (sclera, iris, cornea of an eye): instead of the four maps above, the iris's one
  // diffuse normal in the eye's frame (0.5 + 0.5 n), polar layout u = angle / 2 pi + 0.5,
  // t = 1 - row = pupil (0) to limbus (1), lit through the analytic cornea (spec 1.5: "the
  // Virtual Light Stage technique to compute hybrid normals as observed through the refractive
  // cornea"). The texture slot normal_iris; size / 2 texels square.
  bool irisMap = false;
  Image irisNormal;
  Medium medium;
  glm::dvec3 profileD{0.0};      // Burley d per channel, mm (0: none)
  size_t texelsCovered = 0, texelsOverlapping = 0;
  double texelWorldSize = 0.0;   // scene units
  bool detailResolved = false;   // the skin detail was applied (pore spacing >= 3 texels)
  uint64_t rays = 0;
  double seconds = 0.0;
};

struct BakeCancelled {};  // thrown by bakePart when the cancel flag is raised

// Progress: fraction in [0, 1] of the part's work; called from the calling thread only.
using BakeProgressFn = std::function<void(double fraction, uint64_t rays)>;

// Bakes part `partIndex` of `scene`. Throws std::runtime_error with a one-line reason when the
// part cannot be baked (no UVs, ...), BakeCancelled when *cancel becomes true.
LightStageMaps bakePart(const SceneParts& scene, const RayScene& rays, int partIndex, const Look& look,
                        const LightStageSettings& settings, const BakeProgressFn& progress = {},
                        const std::atomic<bool>* cancel = nullptr);

// The pupil radius the iris bake maps t = 0 to, mm (the map's t spans pupil to limbus whatever
// the pupil does; the normal varies slowly along it). pupil.diameter / 2.
double irisBakePupilRadius(const Look& look);

// The diffuse albedo a part's surface has in the bake (interreflection and the uniform image):
// the look's constant for its shading model (skin from the colour model).
glm::vec3 bakeAlbedo(ShadingModel model, const Look& look);

// The detail height of skin at uv-space millimetres q (pores and fine wrinkles), mm; and its
// gradient by central differences. Procedural, seedless (the same skin for every bake).
float skinDetailHeight(const glm::vec2& qMm, double scaleMm);

}  // namespace eyetooth
