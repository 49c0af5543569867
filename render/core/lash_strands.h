// The procedural eyelash strands of shaders/common_lashes.glsl on the CPU (the path tracer's
// lashes, render/offline/path_tracer.h): the same PCG3D hashes, strand layout and coverage, so
// both renderers draw the same strands. Strand coordinates c as render/core/part_geometry.h's
// lashStrandCoordinates: x mm along the lid from the card's end, y root 0 .. tip 1, z x / card
// length, w card index (negative: a lower lid's card).
#pragma once
#include <glm/glm.hpp>

namespace eyetooth {

class Look;

struct LashStrandParams {
  float density = 2.0f, lowerDensity = 0.4f, spread = 0.8f, thickness = 0.1f;  // eyelashes.*
  static LashStrandParams fromLook(const Look& look);
};

// Coverage in [0, 1] of a footprint (mm along the lid, card heights along the strand) at c by
// strands: lashCoverage(c, footprint).coverage of common_lashes.glsl.
float lashCoverage(const glm::vec4& c, const glm::vec2& footprint, const LashStrandParams& p);

}  // namespace eyetooth
