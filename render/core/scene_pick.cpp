#include "render/core/scene_pick.h"

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>
#include <limits>

namespace eyetooth {

namespace {

// Möller & Trumbore 1997, "Fast, minimum storage ray/triangle intersection"; no culling.
bool intersect(const glm::vec3& o, const glm::vec3& d, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c,
               float& t) {
  const glm::vec3 e1 = b - a, e2 = c - a;
  const glm::vec3 p = glm::cross(d, e2);
  const float det = glm::dot(e1, p);
  if (std::abs(det) < 1e-20f) return false;  // parallel or degenerate
  const float inv = 1.0f / det;
  const glm::vec3 s = o - a;
  const float u = glm::dot(s, p) * inv;
  if (u < 0.0f || u > 1.0f) return false;
  const glm::vec3 q = glm::cross(s, e1);
  const float v = glm::dot(d, q) * inv;
  if (v < 0.0f || u + v > 1.0f) return false;
  t = glm::dot(e2, q) * inv;
  return t > 0.0f;
}

}  // namespace

std::vector<PartHit> pickParts(const SceneParts& scene, glm::vec3 rayOrigin, glm::vec3 rayDir) {
  std::vector<PartHit> hits;
  for (size_t i = 0; i < scene.parts.size(); ++i) {
    const ScenePart& part = scene.parts[i];
    if (!part.visible || !part.mesh || part.model == ShadingModel::Hidden) continue;
    // The ray in object space, direction not renormalised: t stays the world ray's parameter.
    const glm::mat4 inv = glm::inverse(part.transform);
    const glm::vec3 o = glm::vec3(inv * glm::vec4(rayOrigin, 1.0f));
    const glm::vec3 d = glm::vec3(inv * glm::vec4(rayDir, 0.0f));
    const auto& pos = part.mesh->positions;
    const auto& idx = part.mesh->indices;
    float best = std::numeric_limits<float>::infinity();
    for (size_t k = 0; k + 2 < idx.size(); k += 3) {
      const uint32_t a = idx[k], b = idx[k + 1], c = idx[k + 2];
      if (a >= pos.size() || b >= pos.size() || c >= pos.size()) continue;
      float t;
      if (intersect(o, d, pos[a], pos[b], pos[c], t) && t < best) best = t;
    }
    if (std::isfinite(best)) hits.push_back({int(i), best});
  }
  std::stable_sort(hits.begin(), hits.end(), [](const PartHit& x, const PartHit& y) { return x.t < y.t; });
  return hits;
}

int pickPart(const SceneParts& scene, glm::vec3 rayOrigin, glm::vec3 rayDir, float* tHit) {
  const std::vector<PartHit> hits = pickParts(scene, rayOrigin, rayDir);
  if (hits.empty()) return -1;
  if (tHit) *tHit = hits.front().t;
  return hits.front().part;
}

}  // namespace eyetooth
