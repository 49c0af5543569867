// Background pass: what is seen behind the scene (background.mode: the environment, the
// blurred environment, or background.color), drawn into FrameTargets::linear where the
// depth is still 1 after the surface pass. Inputs: camera, look, environment (may be
// null: colour only), depth. Output: linear (alpha 0 on background pixels).
#pragma once

namespace eyetooth {

struct Camera;
struct FrameTargets;
class EnvironmentGpu;
class Look;
class ShaderLibrary;

void runBackgroundPass(ShaderLibrary& shaders, const Camera& camera, const Look& look, const EnvironmentGpu* env,
                       FrameTargets& targets);

}  // namespace eyetooth
