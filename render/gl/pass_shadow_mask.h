// Skin's shadow mask (shadow.skin_resolution = half; issue 14, docs/SHADOWS.md): the skin's
// PCSS at one in four pixels. Before the surface pass, the skin's parts are drawn at half size
// (a float viewport of w/2 × h/2, so mask texel (i, j) is the full-size point (2i + 1, 2j + 1))
// by shaders/shadow_mask.frag: each texel holds the visibility of every shadow map there and its
// distance to the camera. skin.frag's ET_SHADOW_MASK variant then takes its visibilities from
// the four texels around each pixel, weighted bilinearly and by distance
// (common_shadow.glsl beginShadowsFromMask), instead of filtering the maps itself.
// Inputs: scene (its skin objects and shadow maps), camera, look. Output: FrameTargets::shadowMask.
#pragma once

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

void runShadowMaskPass(ShaderLibrary& shaders, const Scene& scene, const Camera& camera, const Look& look,
                       FrameTargets& targets);

}  // namespace eyetooth
