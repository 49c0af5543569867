#include "render/core/camera.h"

#include <glm/gtc/matrix_transform.hpp>

#include "render/core/params.h"

namespace eyetooth {

Camera Camera::fromLook(const Look& look) {
  Camera c;
  c.position = look.v3(P::camera_position);
  c.target = look.v3(P::camera_target);
  c.fovYDeg = look.f(P::camera_fov);
  if (glm::length(c.position - c.target) < 1e-6f) c.target = c.position - glm::vec3(0, 0, 1);
  // Near/far follow the viewing distance so millimetre and unit scenes both get good depth precision.
  const float dist = glm::length(c.position - c.target);
  c.nearPlane = dist * 0.01f;
  c.farPlane = dist * 100.0f;
  glm::vec3 fwd = glm::normalize(c.target - c.position);
  if (std::abs(glm::dot(fwd, c.up)) > 0.999f) c.up = glm::vec3(0, 0, -1);
  return c;
}

glm::mat4 Camera::view() const { return glm::lookAt(position, target, up); }

glm::mat4 Camera::projection(float aspect) const {
  const glm::mat4 p = glm::perspective(glm::radians(fovYDeg), aspect, nearPlane, farPlane);
  if (jitterNdc == glm::vec2(0.0f)) return p;
  // ndc' = ndc + jitter: clip' = clip + jitter * clip.w.
  glm::mat4 t(1.0f);
  t[3][0] = jitterNdc.x;
  t[3][1] = jitterNdc.y;
  return t * p;
}

void Camera::primaryRay(double px, double py, int w, int h, glm::dvec3& origin, glm::dvec3& dir) const {
  const glm::dvec3 f = glm::normalize(glm::dvec3(target) - glm::dvec3(position));
  const glm::dvec3 r = glm::normalize(glm::cross(f, glm::dvec3(up)));
  const glm::dvec3 u = glm::cross(r, f);
  const double t = std::tan(glm::radians(double(fovYDeg)) * 0.5);
  const double aspect = double(w) / double(h);
  const double sx = (2.0 * px / w - 1.0) * t * aspect;
  const double sy = (1.0 - 2.0 * py / h) * t;
  origin = glm::dvec3(position);
  dir = glm::normalize(f + sx * r + sy * u);
}

float focalLengthFromFov(float fovYDeg) { return 12.0f / std::tan(glm::radians(fovYDeg) * 0.5f); }
float fovFromFocalLength(float focalMm) { return glm::degrees(2.0f * std::atan(12.0f / focalMm)); }

}  // namespace eyetooth
