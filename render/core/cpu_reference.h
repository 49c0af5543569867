// A CPU reference renderer of the spec's shading in double precision: ray-traced
// spheres, the same formulas as shaders/ (from render/core/shading.h), no GPU tables.
// The oracle for GPU output in tests.
#pragma once
#include <glm/glm.hpp>
#include <vector>

#include "render/core/image.h"

namespace eyetooth {

class Look;

// Environment light for the reference, integrated numerically in double precision over
// the ORIGINAL equirect map (never the GPU's prefiltered tables). Per map, a pyramid of
// solid-angle-weighted 2x2 box downsamples is precomputed; each integral runs over the
// coarsest level whose texels are at most a quarter of the lobe's width (sigma ~ 1/sqrt(n)
// rad) and at most pi/128 (1.4 deg: a sun moves by at most 0.7 deg), e.g. 256x128 for
// diffuse and k <= 50, 512x256 for k = 800 (docs/ENVIRONMENT.md).
class EnvironmentReference {
public:
  explicit EnvironmentReference(const Image& equirect);  // linear RGBA, row 0 = +y
  // sum L(w) lobe(w) dOmega / sum lobe(w) dOmega with lobe = max(0, dir.w)^n, in the map's
  // own frame: the normalised Phong lobe ((n+1)/2pi) max(0, dir.w)^n; n = 1 is E_d (irradiance/pi).
  glm::dvec3 lobe(const glm::dvec3& dir, double n) const;
  glm::dvec3 diffuse(const glm::dvec3& n) const { return lobe(n, 1.0); }           // E_d
  glm::dvec3 specular(const glm::dvec3& r, double k) const { return lobe(r, k / 4.0); }  // E_k

private:
  struct Level {
    int w = 0, h = 0;
    std::vector<glm::dvec3> radiance;        // w*h
    std::vector<double> solidAngle, cosT, sinT, theta;  // per row
    std::vector<double> cosP, sinP;          // per column
  };
  std::vector<Level> levels_;
};

struct ReferenceOptions {
  bool diffuse = true;    // include D
  bool specular = true;   // include S
  // With env.enabled: this map; null: the look's env.path (or the built-in studio) is loaded.
  const EnvironmentReference* environment = nullptr;
};

// Shades a unit sphere at the origin (scene.model = sphere) as seen by the look's
// camera, lit by the look's enabled lights, with the surface.* material. Returns
// linear radiance × 2^post.exposure, RGBA; background pixels hold
// background.color with alpha 0.
Image renderReferenceSphere(const Look& look, int width, int height, const ReferenceOptions& options = {});

// Radiance leaving point p with normals/view for the look's lights (no exposure).
glm::dvec3 shadeReferencePoint(const Look& look, const glm::dvec3& p, const glm::dvec3& ng, const glm::dvec3& v,
                               const ReferenceOptions& options);

// A surface point of the skin model (shaders/skin.frag): world position, geometry normal,
// view direction, the per-channel diffuse normals and the specular normal (already decoded
// from the hybrid maps; all = ng without maps), and the UV for the face regions.
struct SkinPoint {
  glm::dvec3 p, ng, v;
  glm::dvec3 nd[3];
  glm::dvec3 ns;
  glm::dvec2 uv{0.0};
};

// Radiance of the skin model at one point for the look's lights and environment (no exposure):
// D per channel with the soft terminator, S = (1 - w) S(k) + w S(k_2) with skin.* from
// materialConstants(look, "skin"), the albedo from the colour model and its face regions.
glm::dvec3 shadeSkinPoint(const Look& look, const SkinPoint& s, const ReferenceOptions& options);
// The face-region albedo multiplier of skin.frag's regionTint() at uv (1 without regions).
glm::dvec3 skinRegionTintAt(const Look& look, const glm::dvec2& uv);
// The same from skin's constants, materialConstants(look, "skin") (computed once by callers
// that shade many points: the colour model is costly).
struct MaterialConstants;
glm::dvec3 skinRegionTint(const MaterialConstants& skin, const glm::dvec2& uv);
// One region's mask at q = (u, 1 - v): 1 inside its inner radius, a smoothstep to 0 at its edge.
struct SkinRegion;
double skinRegionMask(const SkinRegion& region, const glm::dvec2& q);

}  // namespace eyetooth
