// Screen-space ambient occlusion (spec 1.2.3): a horizon-based estimate from
// FrameTargets::depth and ::normalMaterial into ::aoRaw, then an edge-aware
// blur into ::ao. Inputs: the camera's projection and view. AO = 1 on open
// surfaces and decreases in creases; see shaders/post_ao.frag.
#pragma once
#include <glm/glm.hpp>

namespace eyetooth {

struct FrameTargets;
class Look;
class PassTimer;
class ShaderLibrary;

// Which half of the pass runs: both, or one (a frame in steps runs them as two steps, the
// estimate first; Renderer::beginFrame).
enum class AoStage { Both, Estimate, Blur };

// `timer` (may be null) times the estimate as "ao" and the blur as "blur". With ao.enabled
// off, the estimate sets ::ao to 1 and the blur does nothing.
void runAoPass(ShaderLibrary& shaders, const Look& look, const glm::mat4& projection, const glm::mat4& view,
               FrameTargets& targets, PassTimer* timer = nullptr, AoStage stage = AoStage::Both);

}  // namespace eyetooth
