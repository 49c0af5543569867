// Skin's shadow mask (shadow.skin_resolution = half; issue 14, docs/SHADOWS.md): the skin's
// PCSS at one in four pixels. Before the surface pass, the skin's parts are drawn at half size
// (a float viewport of w/2 × h/2, so mask texel (i, j) is the full-size point (2i + 1, 2j + 1))
// by shaders/shadow_mask.frag: each texel holds the visibility of every shadow map there and its
// distance to the camera. skin.frag's ET_SHADOW_MASK variant then takes its visibilities from
// the four texels around each pixel, weighted bilinearly and by distance
// (common_shadow.glsl beginShadowsFromMask), instead of filtering the maps itself.
// Inputs: scene (its skin objects and shadow maps), camera, look. Output: FrameTargets::shadowMask.
#pragma once
#include <cstddef>

namespace eyetooth {

struct Camera;
struct FrameTargets;
struct Scene;
struct SceneObject;
class Look;
class ShaderLibrary;

// Whether a frame of this scene and look shades its skin from a mask: shadow.skin_resolution =
// half, a shadow map in use (after the shadow pass) and a part that reads it.
bool shadowMaskWanted(const Scene& scene, const Look& look);
// The parts that read the mask (and the mask pass draws): the opaque skin.frag ones.
bool readsShadowMask(const SceneObject& object);

// Where a mask drawn over several calls stands: the next part (an index into scene.objects)
// and triangle. The parts' order is the scene's, so the mask is the same as one call's (each
// texel keeps the nearest fragment, ties the first drawn).
struct ShadowMaskCursor {
  bool started = false;  // cleared, some triangles drawn
  size_t object = 0, triangle = 0;
};

// Draws the mask. With trianglesPerCall > 0 and a cursor, at most that many triangles a call
// (a big mesh in the editor's steps): false while triangles are left (call again with the same
// scene, camera, look and cursor), true once the mask is complete.
bool runShadowMaskPass(ShaderLibrary& shaders, const Scene& scene, const Camera& camera, const Look& look,
                       FrameTargets& targets, size_t trianglesPerCall = 0, ShadowMaskCursor* cursor = nullptr);

}  // namespace eyetooth
