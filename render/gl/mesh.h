// The GPU copy of a MeshData (render/core/mesh_data.h): one VAO with the
// ET_ATTR_* attribute locations. ET_ATTR_PART_DATA holds the part's derived per-vertex
// data when given (render/core/part_geometry.h), else zeros.
#pragma once
#include <cstdint>

#include "render/core/mesh_data.h"
#include "render/gl/gl.h"

namespace eyetooth {

class GpuMesh {
public:
  GpuMesh() = default;
  explicit GpuMesh(const MeshData& data, const std::vector<glm::vec4>* partData = nullptr);
  ~GpuMesh();
  GpuMesh(GpuMesh&& o) noexcept;
  GpuMesh& operator=(GpuMesh&& o) noexcept;
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;
  void draw() const;
  // Triangles [first, first + count) of the index buffer (count clipped to the end).
  void drawTriangles(size_t first, size_t count) const;
  size_t triangleCount() const { return size_t(indexCount_) / 3; }
  // Unique per upload in this process (moves keep it): what a cache of derived GPU data
  // (the shadow maps) compares, since a freed mesh's address or GL names can be reused.
  uint64_t generation() const { return generation_; }

private:
  void release();
  GLuint vao_ = 0, vbo_ = 0, ibo_ = 0;
  GLsizei indexCount_ = 0;
  uint64_t generation_ = 0;
};

}  // namespace eyetooth
