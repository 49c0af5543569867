#include "render/core/mesh_data.h"

#include <cmath>

#include "shaders/common_constants.h"

namespace eyetooth {

MeshData makeUvSphere(float radius, int segments, int rings) {
  MeshData m;
  const float pi = float(ET_PI);
  for (int r = 0; r <= rings; ++r) {
    const float v = float(r) / rings;
    const float theta = pi * (1.0f - v);  // polar angle from +y
    for (int s = 0; s <= segments; ++s) {
      const float u = float(s) / segments;
      const float phi = 2.0f * pi * u;
      const glm::vec3 n(std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi));
      m.positions.push_back(n * radius);
      m.normals.push_back(n);
      m.uvs.push_back({u, v});
      m.tangents.push_back({std::cos(phi), 0.0f, -std::sin(phi), 1.0f});
    }
  }
  const int row = segments + 1;
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      uint32_t a = r * row + s, b = a + 1, c = a + row, d = c + 1;
      m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
    }
  return m;
}

void applyMorphs(const MeshData& mesh, const std::vector<float>& weights, std::vector<glm::vec3>& positions,
                 std::vector<glm::vec3>& normals) {
  positions = mesh.positions;
  normals = mesh.normals;
  normals.resize(positions.size(), glm::vec3(0, 0, 1));
  bool moved = false;
  for (const MorphTarget& m : mesh.morphs) {
    const float w = m.target >= 0 && size_t(m.target) < weights.size() ? weights[size_t(m.target)] : 0.0f;
    if (w == 0.0f) continue;
    moved = true;
    for (size_t k = 0; k < m.indices.size(); ++k) {
      const uint32_t v = m.indices[k];
      if (v >= positions.size()) continue;
      positions[v] += w * m.deltaPositions[k];
      if (k < m.deltaNormals.size()) normals[v] += w * m.deltaNormals[k];
    }
  }
  if (!moved) return;
  for (glm::vec3& n : normals) {
    const float len = glm::length(n);
    n = len > 1e-20f ? n / len : glm::vec3(0, 0, 1);
  }
}

}  // namespace eyetooth
