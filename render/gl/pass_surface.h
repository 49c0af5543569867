// Surface pass: shades every scene object into FrameTargets::linear (+ depth).
// Inputs: scene, camera, look (materials, lights). Output: linear radiance.
#pragma once

namespace eyetooth {

struct Camera;
struct FrameTargets;
struct Scene;
class Look;
class ShaderLibrary;

void runSurfacePass(ShaderLibrary& shaders, const Scene& scene, const Camera& camera, const Look& look,
                    FrameTargets& targets);

}  // namespace eyetooth
