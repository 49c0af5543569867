// Surface pass: shades every scene object into FrameTargets::linear (+ depth).
// Inputs: scene, camera, look (materials, lights). Output: linear radiance.
// SurfaceShading::Baseline draws the same opaque geometry with surface_baseline.frag
// (the bench's reference cost: Lambert + unnormalized Blinn-Phong) and no overlays.
// With a timer, each draw is timed as "surface.<shader>" (e.g. surface.skin: the bench's
// breakdown of the pass by material shader); the clears and state as "surface".
#pragma once
#include <cstddef>

namespace eyetooth {

struct Camera;
struct FrameTargets;
struct Scene;
class Look;
class PassTimer;
class ShaderLibrary;

enum class SurfaceShading { Look, Baseline };

// A surface pass drawn over several calls (Renderer's stepped frames): the next of
// scene.objects to draw (0 before the first call, which clears the targets), and how many
// objects the scene had then (a call that finds another count draws the band again from 0).
struct SurfaceCursor {
  size_t object = 0;
  size_t objects = 0;
};

// With `cursor` and `msPerCall` > 0 the pass stops after the draw that takes this call past
// `msPerCall` ms since it began, when a part to draw is left, and returns false: the next call
// goes on from the cursor. On a CPU rasterizer a draw's time on this thread is its vertex work
// and, at a program's first draw in a new state, llvmpipe's compile of its draw-time variant
// (~5-40 ms each, from Mesa's disk cache too); the rasterization runs on its threads meanwhile.
// True when every object is drawn (the cursor is then back at 0). Without a cursor: the whole
// pass, always true. The image is the same either way.
bool runSurfacePass(ShaderLibrary& shaders, const Scene& scene, const Camera& camera, const Look& look,
                    FrameTargets& targets, SurfaceShading shading = SurfaceShading::Look,
                    PassTimer* timer = nullptr, SurfaceCursor* cursor = nullptr, double msPerCall = 0.0);

}  // namespace eyetooth
