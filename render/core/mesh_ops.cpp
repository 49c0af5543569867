// Vertex normals and tangents of triangle meshes (render/core/mesh_import.h).
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "render/core/mesh_import.h"

namespace eyetooth {

namespace {

// Dense ids for arbitrary keys: identity when the keys are already small.
std::vector<uint32_t> denseKeys(const std::vector<uint32_t>& key, size_t n, size_t& count) {
  std::vector<uint32_t> out(n);
  if (key.size() != n) {
    for (size_t i = 0; i < n; ++i) out[i] = uint32_t(i);
    count = n;
    return out;
  }
  const uint32_t maxKey = n ? *std::max_element(key.begin(), key.end()) : 0;
  if (size_t(maxKey) < 4 * n + 16) {
    count = size_t(maxKey) + 1;
    return key;
  }
  std::unordered_map<uint32_t, uint32_t> ids;
  ids.reserve(n);
  for (size_t i = 0; i < n; ++i) out[i] = ids.emplace(key[i], uint32_t(ids.size())).first->second;
  count = ids.size();
  return out;
}

glm::vec3 anyPerpendicular(const glm::vec3& n) {
  const glm::vec3 a = std::fabs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  return glm::normalize(glm::cross(a, n));
}

float cornerAngle(const glm::vec3& e0, const glm::vec3& e1) {
  const float l = glm::length(e0) * glm::length(e1);
  if (l <= 0.0f) return 0.0f;
  return std::acos(std::clamp(glm::dot(e0, e1) / l, -1.0f, 1.0f));
}

}  // namespace

void computeNormals(MeshData& mesh, const std::vector<uint32_t>& smoothKey) {
  const size_t n = mesh.positions.size();
  size_t keyCount = 0;
  const std::vector<uint32_t> key = denseKeys(smoothKey, n, keyCount);
  std::vector<glm::vec3> acc(keyCount, glm::vec3(0.0f));
  const auto& p = mesh.positions;
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const uint32_t i[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
    if (i[0] >= n || i[1] >= n || i[2] >= n) continue;
    const glm::vec3 c = glm::cross(p[i[1]] - p[i[0]], p[i[2]] - p[i[0]]);
    const float len = glm::length(c);
    if (!(len > 0.0f)) continue;
    const glm::vec3 fn = c / len;
    for (int k = 0; k < 3; ++k) {
      const glm::vec3& a = p[i[k]];
      const float w = cornerAngle(p[i[(k + 1) % 3]] - a, p[i[(k + 2) % 3]] - a);
      acc[key[i[k]]] += w * fn;
    }
  }
  mesh.normals.resize(n);
  for (size_t v = 0; v < n; ++v) {
    const glm::vec3 a = acc[key[v]];
    const float len = glm::length(a);
    mesh.normals[v] = len > 1e-30f ? a / len : glm::vec3(0, 0, 1);
  }
}

void computeTangents(MeshData& mesh) {
  const size_t n = mesh.positions.size();
  mesh.normals.resize(n, glm::vec3(0, 0, 1));
  mesh.uvs.resize(n, glm::vec2(0.0f));
  std::vector<glm::vec3> tan(n, glm::vec3(0.0f)), bit(n, glm::vec3(0.0f));
  const auto& p = mesh.positions;
  const auto& uv = mesh.uvs;
  // Lengyel 2001, "Computing Tangent Space Basis Vectors for an Arbitrary Mesh".
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
    if (a >= n || b >= n || c >= n) continue;
    const glm::vec3 e1 = p[b] - p[a], e2 = p[c] - p[a];
    const glm::vec2 d1 = uv[b] - uv[a], d2 = uv[c] - uv[a];
    const float det = d1.x * d2.y - d2.x * d1.y;
    if (!(std::fabs(det) > 1e-20f)) continue;
    const float r = 1.0f / det;
    const glm::vec3 s = (e1 * d2.y - e2 * d1.y) * r;
    const glm::vec3 u = (e2 * d1.x - e1 * d2.x) * r;
    if (!std::isfinite(s.x + s.y + s.z + u.x + u.y + u.z)) continue;
    for (uint32_t v : {a, b, c}) {
      tan[v] += s;
      bit[v] += u;
    }
  }
  mesh.tangents.resize(n);
  for (size_t v = 0; v < n; ++v) {
    const glm::vec3 nn = mesh.normals[v];
    glm::vec3 t = tan[v] - nn * glm::dot(nn, tan[v]);
    const float len = glm::length(t);
    if (!(len > 1e-20f)) {
      mesh.tangents[v] = glm::vec4(anyPerpendicular(nn), 1.0f);
      continue;
    }
    t /= len;
    const float w = glm::dot(glm::cross(nn, t), bit[v]) < 0.0f ? -1.0f : 1.0f;
    mesh.tangents[v] = glm::vec4(t, w);
  }
}

}  // namespace eyetooth
