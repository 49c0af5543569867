#include "render/core/shadow_view.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace eyetooth {

namespace {

glm::mat4 lookFrom(const glm::vec3& eye, const glm::vec3& centre) {
  const glm::vec3 f = glm::normalize(centre - eye);
  const glm::vec3 up = std::abs(f.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
  return glm::lookAt(eye, centre, up);
}

float halfAngleTan(float diameterDeg) { return std::tan(glm::radians(0.5f * std::max(diameterDeg, 0.0f))); }

}  // namespace

std::optional<ShadowView> directionalShadowView(const glm::vec3& towardsLight, const glm::vec3& centre, float radius,
                                                float softnessDeg) {
  if (!(radius > 0.0f) || !(glm::length(towardsLight) > 0.0f)) return std::nullopt;
  const glm::vec3 l = glm::normalize(towardsLight);
  ShadowView v;
  // The eye sits 2r out along l: the sphere spans view depths r..3r (a little margin each side).
  v.view = lookFrom(centre + l * (2.0f * radius), centre);
  v.perspective = false;
  v.scale = radius;
  v.nearPlane = 0.98f * radius;
  v.farPlane = 3.02f * radius;
  v.viewProj = glm::ortho(-radius, radius, -radius, radius, v.nearPlane, v.farPlane) * v.view;
  v.sourceSize = halfAngleTan(softnessDeg);
  return v;
}

std::optional<ShadowView> pointShadowView(const glm::vec3& position, const glm::vec3& centre, float radius,
                                          float softnessDeg) {
  const float d = glm::length(position - centre);
  if (!(radius > 0.0f) || !(d > 1.02f * radius)) return std::nullopt;
  ShadowView v;
  v.view = lookFrom(position, centre);
  v.perspective = true;
  v.scale = radius / std::sqrt(d * d - radius * radius);  // the cone tangent to the sphere
  v.nearPlane = std::max(d - 1.02f * radius, 1e-3f * d);
  v.farPlane = d + 1.02f * radius;
  v.viewProj = glm::perspective(2.0f * std::atan(v.scale), 1.0f, v.nearPlane, v.farPlane) * v.view;
  v.sourceSize = d * halfAngleTan(softnessDeg);
  return v;
}

glm::vec3 shadowMapCoord(const ShadowView& v, const glm::vec3& p) {
  const glm::vec3 q = glm::vec3(v.view * glm::vec4(p, 1.0f));
  const float depth = -q.z;
  const float s = v.perspective ? v.scale * std::max(depth, 1e-6f) : v.scale;
  return {0.5f + 0.5f * q.x / s, 0.5f + 0.5f * q.y / s, depth};
}

float shadowTexelSize(const ShadowView& v, float depth, int resolution) {
  return 2.0f * v.scale * (v.perspective ? depth : 1.0f) / float(std::max(resolution, 1));
}

}  // namespace eyetooth
