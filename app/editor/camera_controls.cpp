#include "app/editor/camera_controls.h"

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>

namespace eyetooth::editor {

namespace {
constexpr float kDegPerPixel = 0.25f;
constexpr float kMaxPitchDeg = 89.0f;
constexpr float kMinDistance = 1e-3f;

glm::vec3 clampToRange(P id, glm::vec3 v) {
  const ParamDesc& d = paramDesc(id);
  return glm::clamp(v, glm::vec3(d.min), glm::vec3(d.max));
}
}  // namespace

void orbitCamera(Look& look, float dx, float dy) {
  const glm::vec3 target = look.v3(P::camera_target);
  glm::vec3 off = look.v3(P::camera_position) - target;
  const float dist = std::max(glm::length(off), kMinDistance);
  float yaw = std::atan2(off.x, off.z);
  float pitch = std::asin(std::clamp(off.y / dist, -1.0f, 1.0f));
  yaw -= glm::radians(dx * kDegPerPixel);
  pitch += glm::radians(dy * kDegPerPixel);
  pitch = std::clamp(pitch, glm::radians(-kMaxPitchDeg), glm::radians(kMaxPitchDeg));
  off = dist * glm::vec3(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
  look.setV3(P::camera_position, clampToRange(P::camera_position, target + off));
}

void panCamera(Look& look, float dx, float dy, float viewportHeight) {
  const glm::vec3 pos = look.v3(P::camera_position), target = look.v3(P::camera_target);
  const glm::vec3 fwd = target - pos;
  const float dist = glm::length(fwd);
  if (dist < kMinDistance || viewportHeight < 1.0f) return;
  const glm::vec3 f = fwd / dist;
  glm::vec3 right = glm::cross(f, glm::vec3(0, 1, 0));
  if (glm::length(right) < 1e-6f) right = glm::vec3(1, 0, 0);
  right = glm::normalize(right);
  const glm::vec3 up = glm::cross(right, f);
  // World units per pixel at the target's depth.
  const float unitsPerPixel = 2.0f * dist * std::tan(glm::radians(look.f(P::camera_fov)) * 0.5f) / viewportHeight;
  const glm::vec3 delta = (-dx * right + dy * up) * unitsPerPixel;
  look.setV3(P::camera_position, clampToRange(P::camera_position, pos + delta));
  look.setV3(P::camera_target, clampToRange(P::camera_target, target + delta));
}

void zoomCamera(Look& look, float steps) {
  const glm::vec3 target = look.v3(P::camera_target);
  const glm::vec3 off = look.v3(P::camera_position) - target;
  const float dist = glm::length(off);
  if (dist < 1e-12f) return;
  const float newDist = std::max(dist * std::pow(0.9f, steps), kMinDistance);
  look.setV3(P::camera_position, clampToRange(P::camera_position, target + off * (newDist / dist)));
}

}  // namespace eyetooth::editor
