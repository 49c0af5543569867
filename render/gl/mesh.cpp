#include "render/gl/mesh.h"

#include <algorithm>

#include <atomic>
#include <cmath>

#include <glm/common.hpp>

#include "shaders/common_constants.h"

namespace eyetooth {

GpuMesh::GpuMesh(const MeshData& data, const std::vector<glm::vec4>* partData) {
  const size_t n = data.positions.size();
  constexpr int kStride = 16;
  std::vector<float> interleaved;
  interleaved.reserve(n * kStride);
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (size_t i = 0; i < n; ++i) {
    const glm::vec3 p = data.positions[i];
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
    const glm::vec3 nn = i < data.normals.size() ? data.normals[i] : glm::vec3(0, 0, 1);
    const glm::vec2 uv = i < data.uvs.size() ? data.uvs[i] : glm::vec2(0);
    const glm::vec4 t = i < data.tangents.size() ? data.tangents[i] : glm::vec4(1, 0, 0, 1);
    const glm::vec4 d = partData && i < partData->size() ? (*partData)[i] : glm::vec4(0.0f);
    interleaved.insert(interleaved.end(),
                       {p.x, p.y, p.z, nn.x, nn.y, nn.z, uv.x, uv.y, t.x, t.y, t.z, t.w, d.x, d.y, d.z, d.w});
  }
  glCreateVertexArrays(1, &vao_);
  glCreateBuffers(1, &vbo_);
  glCreateBuffers(1, &ibo_);
  glNamedBufferStorage(vbo_, GLsizeiptr(interleaved.size() * sizeof(float)), interleaved.data(), 0);
  // The full list, then the preview's when the mesh has one (a big mesh's interaction frames
  // draw that part); one that indexes past the vertices is not used.
  const std::vector<uint32_t>& preview = data.previewIndices;
  const bool hasPreview = preview.size() >= 3 &&
                          std::all_of(preview.begin(), preview.end(), [n](uint32_t i) { return i < n; });
  const size_t bytes = data.indices.size() * sizeof(uint32_t), previewBytes = hasPreview ? preview.size() * sizeof(uint32_t) : 0;
  glNamedBufferStorage(ibo_, GLsizeiptr(bytes + previewBytes), nullptr, GL_DYNAMIC_STORAGE_BIT);
  if (bytes) glNamedBufferSubData(ibo_, 0, GLsizeiptr(bytes), data.indices.data());
  if (previewBytes) glNamedBufferSubData(ibo_, GLintptr(bytes), GLsizeiptr(previewBytes), preview.data());
  previewCount_ = hasPreview ? GLsizei(preview.size()) : 0;
  if (lo.x <= hi.x) {
    boundsLo_ = lo;
    boundsHi_ = hi;
  }
  glVertexArrayVertexBuffer(vao_, 0, vbo_, 0, kStride * sizeof(float));
  glVertexArrayElementBuffer(vao_, ibo_);
  const struct { GLuint loc; GLint size; GLuint offset; } attrs[] = {
      {ET_ATTR_POSITION, 3, 0}, {ET_ATTR_NORMAL, 3, 3}, {ET_ATTR_UV, 2, 6}, {ET_ATTR_TANGENT, 4, 8},
      {ET_ATTR_PART_DATA, 4, 12}};
  for (auto& a : attrs) {
    glEnableVertexArrayAttrib(vao_, a.loc);
    glVertexArrayAttribFormat(vao_, a.loc, a.size, GL_FLOAT, GL_FALSE, a.offset * sizeof(float));
    glVertexArrayAttribBinding(vao_, a.loc, 0);
  }
  indexCount_ = GLsizei(data.indices.size());
  static std::atomic<uint64_t> uploads{0};
  generation_ = ++uploads;
}

GpuMesh::~GpuMesh() { release(); }

GpuMesh::GpuMesh(GpuMesh&& o) noexcept { *this = std::move(o); }

GpuMesh& GpuMesh::operator=(GpuMesh&& o) noexcept {
  if (this != &o) {
    release();
    vao_ = o.vao_; vbo_ = o.vbo_; ibo_ = o.ibo_; indexCount_ = o.indexCount_; generation_ = o.generation_;
    previewCount_ = o.previewCount_;
    boundsLo_ = o.boundsLo_;
    boundsHi_ = o.boundsHi_;
    o.vao_ = o.vbo_ = o.ibo_ = 0;
    o.indexCount_ = o.previewCount_ = 0;
    o.generation_ = 0;
  }
  return *this;
}

void GpuMesh::release() {
  if (vao_) glDeleteVertexArrays(1, &vao_);
  if (vbo_) glDeleteBuffers(1, &vbo_);
  if (ibo_) glDeleteBuffers(1, &ibo_);
  vao_ = vbo_ = ibo_ = 0;
}

void GpuMesh::draw(bool preview) const {
  drawTriangles(0, triangleCount(preview), preview);
}

void GpuMesh::drawTriangles(size_t first, size_t count, bool preview) const {
  const size_t n = triangleCount(preview);
  if (first >= n) return;
  count = std::min(count, n - first);
  const size_t start = (preview && previewCount_ > 0 ? size_t(indexCount_) : 0) + 3 * first;
  glBindVertexArray(vao_);
  glDrawElements(GL_TRIANGLES, GLsizei(3 * count), GL_UNSIGNED_INT, reinterpret_cast<const void*>(start * sizeof(uint32_t)));
}

}  // namespace eyetooth
