// The GPU copy of a MeshData (render/core/mesh_data.h): one VAO with the
// ET_ATTR_* attribute locations.
#pragma once
#include "render/core/mesh_data.h"
#include "render/gl/gl.h"

namespace eyetooth {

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
