// Triangle meshes on the CPU: generators, loaders, the CPU reference and the
// offline tools share this layout (no GL). The GPU copy is render/gl/mesh.h.
#pragma once
#include <glm/glm.hpp>
#include <cstdint>
#include <vector>

namespace eyetooth {

struct MeshData {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec2> uvs;
  std::vector<glm::vec4> tangents;   // xyz tangent, w handedness
  std::vector<uint32_t> indices;     // triangles
};

// UV sphere centred at the origin: `segments` around y, `rings` from pole to pole.
// u runs with longitude (0 at +z... increasing towards +x), v from the south pole (0) to the north (1).
MeshData makeUvSphere(float radius, int segments, int rings);

}  // namespace eyetooth
