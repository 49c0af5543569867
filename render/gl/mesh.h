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
  // `preview`: the mesh's preview triangles (MeshData::previewIndices, render/core/
  // mesh_preview.h), uploaded after the full list in the same index buffer; a mesh without them
  // draws its full list either way.
  void draw(bool preview = false) const;
  // Triangles [first, first + count) of the full or preview list (count clipped to its end).
  void drawTriangles(size_t first, size_t count, bool preview = false) const;
  size_t triangleCount(bool preview = false) const {
    return size_t(preview && previewCount_ > 0 ? previewCount_ : indexCount_) / 3;
  }
  bool hasPreview() const { return previewCount_ > 0; }
  // The vertices' object-space bounds (lo > hi: no finite vertex).
  const glm::vec3& boundsLo() const { return boundsLo_; }
  const glm::vec3& boundsHi() const { return boundsHi_; }
  // Unique per upload in this process (moves keep it): what a cache of derived GPU data
  // (the shadow maps) compares, since a freed mesh's address or GL names can be reused.
  uint64_t generation() const { return generation_; }

private:
  void release();
  GLuint vao_ = 0, vbo_ = 0, ibo_ = 0;
  GLsizei indexCount_ = 0;
  GLsizei previewCount_ = 0;  // the preview's indices, after the full list's (0: none)
  glm::vec3 boundsLo_{1.0f}, boundsHi_{-1.0f};
  uint64_t generation_ = 0;
};

}  // namespace eyetooth
