// Surface pass: shades every scene object into FrameTargets::linear (+ depth).
// Inputs: scene, camera, look (materials, lights). Output: linear radiance.
// SurfaceShading::Baseline draws the same opaque geometry with surface_baseline.frag
// (the bench's reference cost: Lambert + unnormalized Blinn-Phong) and no overlays.
// With a timer, each draw is timed as "surface.<shader>" (e.g. surface.skin: the bench's
// breakdown of the pass by material shader); the clears and state as "surface".
#pragma once

namespace eyetooth {

struct Camera;
struct FrameTargets;
struct Scene;
class Look;
class PassTimer;
class ShaderLibrary;

enum class SurfaceShading { Look, Baseline };

void runSurfacePass(ShaderLibrary& shaders, const Scene& scene, const Camera& camera, const Look& look,
                    FrameTargets& targets, SurfaceShading shading = SurfaceShading::Look,
                    PassTimer* timer = nullptr);

}  // namespace eyetooth
