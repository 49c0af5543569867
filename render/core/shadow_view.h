// Light views for shadow maps, without GL: the frustum a shadowed light (or the
// environment's dominant direction) renders its depth map through, fitted to the
// bounding sphere of the scene, and the map coordinates of a world point. The GL pass
// (render/gl/pass_shadow.h) renders through these; shaders/common_shadow.glsl reads
// them back; the tests check both against an analytic occluder. docs/SHADOWS.md.
#pragma once
#include <glm/glm.hpp>
#include <optional>

namespace eyetooth {

struct ShadowView {
  glm::mat4 view{1.0f};      // world -> light view (looks down -z, right-handed)
  glm::mat4 viewProj{1.0f};  // world -> clip: what the caster pass draws through
  bool perspective = false;  // point light (perspective) or directional (orthographic)
  float scale = 1.0f;        // ortho: half-extent of the map (scene units); perspective: tan(half fov)
  float nearPlane = 0.0f, farPlane = 1.0f;  // view-depth range stored in the map (scene units)
  // The source's size for the penumbra (PCSS): ortho: tan(angular radius); perspective:
  // the source radius in scene units (its angular radius seen from the scene centre).
  float sourceSize = 0.0f;
};

// Directional light towards `towardsLight` over the sphere (centre, radius); softnessDeg:
// the source's angular diameter. nullopt for a zero direction or radius.
std::optional<ShadowView> directionalShadowView(const glm::vec3& towardsLight, const glm::vec3& centre, float radius,
                                                float softnessDeg);
// Point light at `position`: a perspective frustum just enclosing the sphere. nullopt when
// the light is inside (or within 2 % of) the sphere: one frustum cannot see everything
// around it, and such a light casts no shadow (docs/SHADOWS.md).
std::optional<ShadowView> pointShadowView(const glm::vec3& position, const glm::vec3& centre, float radius,
                                          float softnessDeg);

// Map coordinates of world point p: x, y in [0,1] across the map, z the view depth (scene units).
glm::vec3 shadowMapCoord(const ShadowView& v, const glm::vec3& p);
// World size of one texel at view depth `depth` for a map of `resolution` texels.
float shadowTexelSize(const ShadowView& v, float depth, int resolution);

}  // namespace eyetooth
