// The path tracer's lights (render/offline/path_tracer.h): the look's lights as cones
// (directional) and spheres (point) of their angular size lightN.softness, in physical units
// (docs/REFERENCE_RENDER.md, Light units), sampled by solid angle and met by rays (MIS).
#pragma once
#include <algorithm>
#include <glm/glm.hpp>
#include <limits>
#include <vector>

#include "render/offline/sampling.h"

namespace eyetooth {
class Look;
namespace pathtrace {

using glm::dvec3;
using sampling::Rng;
using sampling::kInf;
using sampling::kPi;

// A look light as the tracer sees it: a cone of directions (directional) or a sphere (point) of
// the light's angular size; delta when lightN.softness is 0.
struct TracerLight {
  bool directional = true;
  dvec3 dir{0, 0, 1};      // directional: unit, towards the light
  dvec3 pos{0.0};          // point
  dvec3 E{0.0};            // colour x intensity, eyetooth units (irradiance / pi, or intensity / pi)
  double cosHalf = 1.0;    // directional: cos of the cone's half angle (1: delta)
  double radius = 0.0;     // point: sphere radius (0: delta)
  dvec3 Le{0.0};           // radiance of the cone or sphere (physical units: pi E spread over it)
  bool delta() const { return directional ? cosHalf >= 1.0 - 1e-12 : radius <= 0.0; }
};

// A direction towards light `L` from p: unit l, distance, radiance (physical) and solid-angle pdf
// (0 for a delta light, whose "radiance" is then the irradiance pi E at p).
struct LightSample {
  dvec3 l{0.0};
  double dist = kInf, pdf = 0.0;
  dvec3 value{0.0};
  bool valid = false;
};

std::vector<TracerLight> tracerLights(const Look& look, const dvec3& subjectCentre);
dvec3 sampleCone(const dvec3& axis, double cosMax, double u1, double u2);
LightSample sampleLight(const TracerLight& L, const dvec3& p, double u1, double u2);
// Radiance of lights met by the ray (o, d) before tMax (kInf: the ray escaped), with the pdf
// sampleLight would have given that direction (for MIS). Delta lights are never met.
dvec3 lightsAlong(const std::vector<TracerLight>& lights, const dvec3& o, const dvec3& d, double tMax, double& pdfSum);

}  // namespace pathtrace
}  // namespace eyetooth
