// A CPU reference renderer of the spec's shading in double precision: ray-traced
// spheres, the same formulas as shaders/ (from render/shading.h), no GPU tables.
// The oracle for GPU output in tests.
#pragma once
#include <glm/glm.hpp>

#include "render/image.h"

namespace eyetooth {

class Look;

struct ReferenceOptions {
  bool diffuse = true;    // include D
  bool specular = true;   // include S
};

// Shades a unit sphere at the origin (scene.model = sphere) as seen by the look's
// camera, lit by the look's enabled lights, with the surface.* material. Returns
// linear radiance × 2^post.exposure, RGBA; background pixels hold
// background.color with alpha 0.
Image renderReferenceSphere(const Look& look, int width, int height, const ReferenceOptions& options = {});

// Radiance leaving point p with normals/view for the look's lights (no exposure).
glm::dvec3 shadeReferencePoint(const Look& look, const glm::dvec3& p, const glm::dvec3& ng, const glm::dvec3& v,
                               const ReferenceOptions& options);

}  // namespace eyetooth
