// Bounds-checked reads of glTF accessors (tinygltf parses, but checks neither offsets
// against buffers nor sparse indices, and does not apply sparse accessors). Used by
// render/core/mesh_import_gltf.cpp only.
#pragma once
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "render/core/mesh_import_internal.h"

namespace eyetooth::meshio {

// Bounds-checked accessor reads. Every failure names the file and the accessor.
class Accessors {
 public:
  Accessors(const std::string& path, const tinygltf::Model& model) : path_(path), m_(model) {}

  // `comps` floats per element (the accessor's type must have that many components).
  std::vector<float> floats(int index, int comps, const std::string& what) const {
    const tinygltf::Accessor& a = accessor(index, what);
    if (tinygltf::GetNumComponentsInType(uint32_t(a.type)) != comps)
      bad(index, what,
          "has " + std::to_string(tinygltf::GetNumComponentsInType(uint32_t(a.type))) +
              " components per element, expected " + std::to_string(comps));
    const size_t esize = elementSize(a, index, what);
    const unsigned char* d = nullptr;
    size_t stride = 0;
    if (a.bufferView >= 0) {  // validated before anything is allocated
      stride = size_t(std::max(0, a.ByteStride(viewOf(a.bufferView, index, what))));
      if (stride == 0) bad(index, what, "has an invalid byte stride");
      d = view(a.bufferView, a.byteOffset, esize, a.count, stride, index, what);
    }
    std::vector<float> out(a.count * size_t(comps), 0.0f);
    if (d)
      for (size_t i = 0; i < a.count; ++i) convert(d + i * stride, a, comps, &out[i * size_t(comps)]);
    if (a.sparse.isSparse) {
      const std::vector<uint32_t> idx = sparseIndices(a, index, what);
      if (a.sparse.values.byteOffset < 0) bad(index, what, "sparse values have a negative byte offset");
      const unsigned char* d =
          view(a.sparse.values.bufferView, size_t(a.sparse.values.byteOffset), esize, idx.size(), esize, index, what);
      for (size_t k = 0; k < idx.size(); ++k) convert(d + k * esize, a, comps, &out[size_t(idx[k]) * size_t(comps)]);
    }
    for (float x : out)
      if (!std::isfinite(x)) bad(index, what, "holds a value that is not a finite number (NaN or inf)");
    return out;
  }

  std::vector<uint32_t> indices(int index, const std::string& what) const {
    const tinygltf::Accessor& a = accessor(index, what);
    if (a.type != TINYGLTF_TYPE_SCALAR) bad(index, what, "is not SCALAR");
    if (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
      bad(index, what, "has component type " + std::to_string(a.componentType) + ", not an unsigned integer");
    const size_t esize = elementSize(a, index, what);
    const unsigned char* d = nullptr;
    size_t stride = 0;
    if (a.bufferView >= 0) {
      stride = size_t(std::max(0, a.ByteStride(viewOf(a.bufferView, index, what))));
      if (stride == 0) bad(index, what, "has an invalid byte stride");
      d = view(a.bufferView, a.byteOffset, esize, a.count, stride, index, what);
    }
    std::vector<uint32_t> out(a.count, 0);
    if (d)
      for (size_t i = 0; i < a.count; ++i) out[i] = readUint(d + i * stride, a.componentType);
    if (a.sparse.isSparse) {
      const std::vector<uint32_t> idx = sparseIndices(a, index, what);
      if (a.sparse.values.byteOffset < 0) bad(index, what, "sparse values have a negative byte offset");
      const unsigned char* d =
          view(a.sparse.values.bufferView, size_t(a.sparse.values.byteOffset), esize, idx.size(), esize, index, what);
      for (size_t k = 0; k < idx.size(); ++k) out[idx[k]] = readUint(d + k * esize, a.componentType);
    }
    return out;
  }

  size_t count(int index, const std::string& what) const { return accessor(index, what).count; }

  // Bytes of a buffer view, checked against its buffer.
  const unsigned char* viewBytes(int bv, size_t& size, const std::string& what) const {
    if (bv < 0 || size_t(bv) >= m_.bufferViews.size())
      fail(path_, what + ": buffer view " + std::to_string(bv) + " does not exist");
    const tinygltf::BufferView& v = m_.bufferViews[size_t(bv)];
    checkView(v, bv, what);
    size = v.byteLength;
    return m_.buffers[size_t(v.buffer)].data.data() + v.byteOffset;
  }

 private:
  [[noreturn]] void bad(int index, const std::string& what, const std::string& why) const {
    fail(path_, what + ": accessor " + std::to_string(index) + " " + why);
  }

  const tinygltf::Accessor& accessor(int index, const std::string& what) const {
    if (index < 0 || size_t(index) >= m_.accessors.size())
      fail(path_, what + ": accessor " + std::to_string(index) + " does not exist");
    const tinygltf::Accessor& a = m_.accessors[size_t(index)];
    if (a.count > kMaxElements) bad(index, what, "has an implausible count " + std::to_string(a.count));
    return a;
  }

  const tinygltf::BufferView& viewOf(int bv, int index, const std::string& what) const {
    if (bv < 0 || size_t(bv) >= m_.bufferViews.size())
      bad(index, what, "names buffer view " + std::to_string(bv) + ", which does not exist");
    return m_.bufferViews[size_t(bv)];
  }

  // More elements than 3 vertices per triangle of the largest accepted mesh.
  static constexpr size_t kMaxElements = 3 * kMaxMeshTriangles;

  size_t elementSize(const tinygltf::Accessor& a, int index, const std::string& what) const {
    const int cs = tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType));
    const int nc = tinygltf::GetNumComponentsInType(uint32_t(a.type));
    if (cs <= 0 || nc <= 0) bad(index, what, "has an unknown component or element type");
    return size_t(cs) * size_t(nc);
  }

  void checkView(const tinygltf::BufferView& v, int bv, const std::string& what) const {
    if (v.buffer < 0 || size_t(v.buffer) >= m_.buffers.size())
      fail(path_, what + ": buffer view " + std::to_string(bv) + " names buffer " + std::to_string(v.buffer) +
                      ", which does not exist");
    const size_t size = m_.buffers[size_t(v.buffer)].data.size();
    if (v.byteOffset > size || v.byteLength > size - v.byteOffset)
      fail(path_, what + ": buffer view " + std::to_string(bv) + " reaches past the end of buffer " +
                      std::to_string(v.buffer) + " (" + std::to_string(size) + " bytes)");
  }

  // `count` elements of `esize` bytes, `stride` apart, starting `offset` into buffer view `bv`.
  const unsigned char* view(int bv, size_t offset, size_t esize, size_t count, size_t stride, int index,
                            const std::string& what) const {
    if (bv < 0 || size_t(bv) >= m_.bufferViews.size())
      bad(index, what, "names buffer view " + std::to_string(bv) + ", which does not exist");
    const tinygltf::BufferView& v = m_.bufferViews[size_t(bv)];
    checkView(v, bv, what);
    if (count > 0) {
      const unsigned __int128 end = (unsigned __int128)offset + (unsigned __int128)(count - 1) * stride + esize;
      if (end > v.byteLength) bad(index, what, "reads past the end of buffer view " + std::to_string(bv));
    }
    return m_.buffers[size_t(v.buffer)].data.data() + v.byteOffset + offset;
  }

  std::vector<uint32_t> sparseIndices(const tinygltf::Accessor& a, int index, const std::string& what) const {
    const auto& s = a.sparse;
    if (s.count < 0 || size_t(s.count) > a.count) bad(index, what, "has a sparse count out of range");
    const int ct = s.indices.componentType;
    const int cs = tinygltf::GetComponentSizeInBytes(uint32_t(ct));
    if (ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
      bad(index, what, "has sparse indices that are not unsigned integers");
    if (s.indices.byteOffset < 0) bad(index, what, "sparse indices have a negative byte offset");
    const unsigned char* d =
        view(s.indices.bufferView, size_t(s.indices.byteOffset), size_t(cs), size_t(s.count), size_t(cs), index, what);
    std::vector<uint32_t> idx(size_t(s.count));
    for (size_t k = 0; k < idx.size(); ++k) {
      idx[k] = readUint(d + k * size_t(cs), ct);
      if (idx[k] >= a.count)
        bad(index, what,
            "has sparse index " + std::to_string(idx[k]) + " out of range (" + std::to_string(a.count) + " elements)");
    }
    return idx;
  }

  static uint32_t readUint(const unsigned char* p, int ct) {
    if (ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) return *p;
    if (ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    uint32_t v;
    std::memcpy(&v, p, 4);
    return v;
  }

  // One element to floats; normalized integers as the glTF spec maps them.
  static void convert(const unsigned char* p, const tinygltf::Accessor& a, int comps, float* out) {
    const bool norm = a.normalized;
    for (int c = 0; c < comps; ++c) {
      switch (a.componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT:
          std::memcpy(&out[c], p + 4 * c, 4);
          break;
        case TINYGLTF_COMPONENT_TYPE_DOUBLE: {
          double d;
          std::memcpy(&d, p + 8 * c, 8);
          out[c] = float(d);
          break;
        }
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
          const float v = float(int8_t(p[c]));
          out[c] = norm ? std::max(v / 127.0f, -1.0f) : v;
          break;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
          out[c] = norm ? p[c] / 255.0f : float(p[c]);
          break;
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
          int16_t v;
          std::memcpy(&v, p + 2 * c, 2);
          out[c] = norm ? std::max(v / 32767.0f, -1.0f) : float(v);
          break;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
          uint16_t v;
          std::memcpy(&v, p + 2 * c, 2);
          out[c] = norm ? v / 65535.0f : float(v);
          break;
        }
        case TINYGLTF_COMPONENT_TYPE_INT: {
          int32_t v;
          std::memcpy(&v, p + 4 * c, 4);
          out[c] = float(v);
          break;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
          uint32_t v;
          std::memcpy(&v, p + 4 * c, 4);
          out[c] = float(v);
          break;
        }
        default:
          out[c] = 0.0f;
      }
    }
  }

  const std::string& path_;
  const tinygltf::Model& m_;
};

}  // namespace eyetooth::meshio
