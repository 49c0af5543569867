// Triangle meshes: CPU data (generators, tests, the CPU reference) and their
// GPU copies (one VAO with the ET_ATTR_* attribute locations).
#pragma once
#include <glm/glm.hpp>
#include <vector>

#include "render/gl.h"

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

class GpuMesh {
public:
  GpuMesh() = default;
  explicit GpuMesh(const MeshData& data);
  ~GpuMesh();
  GpuMesh(GpuMesh&& o) noexcept;
  GpuMesh& operator=(GpuMesh&& o) noexcept;
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;
  void draw() const;

private:
  void release();
  GLuint vao_ = 0, vbo_ = 0, ibo_ = 0;
  GLsizei indexCount_ = 0;
};

}  // namespace eyetooth
