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

}  // namespace eyetooth
