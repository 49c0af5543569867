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

// `timer` (may be null) times the estimate as "ao" and the blur as "blur".
void runAoPass(ShaderLibrary& shaders, const Look& look, const glm::mat4& projection, const glm::mat4& view,
               FrameTargets& targets, PassTimer* timer = nullptr);

}  // namespace eyetooth
