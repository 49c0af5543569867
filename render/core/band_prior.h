// Where a refined frame's cost lies before any frame of its framing was measured (issue 14: the
// editor's refined frame runs its surface pass in bands of ~30 ms, render/core/interaction.h
// equalCostBands). A new framing (a scene switch, a camera view, the end of an orbit) had bands
// of equal rows, and the eyes-and-teeth scene's band through the irises cost 88 ms of one UI
// frame: the eye shader costs several times the skin's per pixel. This prior spreads each part's
// weight over the rows of its projected bounding box, as wide as the box, so that the first
// frame's bands are already narrow where the dear parts are; the measured frames after it
// replace it. GL-free: CPU-tested.
#pragma once
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace eyetooth {

struct BandPriorPart {
  glm::vec3 lo{0.0f}, hi{0.0f};  // object-space bounds (lo > hi on any axis: empty, skipped)
  glm::mat4 model{1.0f};         // object to world
  float weight = 1.0f;           // cost per covered pixel, relative (kBandPriorWeight*)
};

// Relative costs per pixel by material shader, from the 2026-12-24 measurements on llvmpipe
// (docs/PERFORMANCE.md): the eye's refraction and iris probes, the teeth's translucency.
inline constexpr float kBandPriorWeightEye = 6.0f;
inline constexpr float kBandPriorWeightTeeth = 2.0f;
inline constexpr float kBandPriorWeightDefault = 1.0f;

// Per-row cost (height values, GL rows bottom up, arbitrary units) of the parts seen through
// `viewProj` at width × height: each part adds weight × (its box's projected width in pixels)
// to every row its projected box spans, clipped to the frame. A box around the camera (some
// corners with w <= 0) spans the whole frame, one wholly behind it nothing. Empty for a frame
// without rows. The gums and the tongue are drawn by teeth.frag and weigh as the teeth.
std::vector<double> bandPriorRowCosts(const std::vector<BandPriorPart>& parts, const glm::mat4& viewProj, int width,
                                      int height);

}  // namespace eyetooth
