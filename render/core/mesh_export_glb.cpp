// writeGlb: an ImportedAsset as one binary glTF through tinygltf's writer (metres).
// Every mesh lists every blendshape (the asset's order) so that the names and their
// order survive; a blendshape that does not move a part is an accessor with neither
// buffer view nor sparse values (all zeros, no bytes), the others are sparse.
#include <tiny_gltf.h>

#include <cstring>
#include <sstream>

#include "render/core/atomic_file.h"
#include "render/core/mesh_import_internal.h"

namespace eyetooth {

namespace {

constexpr double kMetresPerMm = 0.001;

class GlbBuilder {
 public:
  tinygltf::Model model;

  GlbBuilder() {
    model.buffers.emplace_back();
    model.asset.version = "2.0";
    model.asset.generator = "eyetooth writeGlb";
  }

  // Appends bytes as a new buffer view (4-byte aligned); returns its index.
  int view(const void* data, size_t bytes, int target) {
    std::vector<unsigned char>& buf = model.buffers[0].data;
    while (buf.size() % 4) buf.push_back(0);
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = buf.size();
    v.byteLength = bytes;
    v.target = target;
    const auto* p = static_cast<const unsigned char*>(data);
    buf.insert(buf.end(), p, p + bytes);
    model.bufferViews.push_back(v);
    return int(model.bufferViews.size() - 1);
  }

  int vec3(const std::vector<glm::vec3>& v, double scale, bool minMax) {
    std::vector<float> f(v.size() * 3);
    for (size_t i = 0; i < v.size(); ++i)
      for (int c = 0; c < 3; ++c) f[3 * i + c] = float(v[i][c] * scale);
    tinygltf::Accessor a;
    a.bufferView = view(f.data(), f.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER);
    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.type = TINYGLTF_TYPE_VEC3;
    a.count = v.size();
    if (minMax) bounds(f, a);
    return push(a);
  }

  int vec2(const std::vector<glm::vec2>& v) {
    std::vector<float> f(v.size() * 2);
    for (size_t i = 0; i < v.size(); ++i) f[2 * i] = v[i].x, f[2 * i + 1] = 1.0f - v[i].y;  // glTF v runs down
    tinygltf::Accessor a;
    a.bufferView = view(f.data(), f.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER);
    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.type = TINYGLTF_TYPE_VEC2;
    a.count = v.size();
    return push(a);
  }

  int indices(const std::vector<uint32_t>& idx, size_t vertexCount) {
    tinygltf::Accessor a;
    a.type = TINYGLTF_TYPE_SCALAR;
    a.count = idx.size();
    if (vertexCount <= 65535) {
      std::vector<uint16_t> s(idx.begin(), idx.end());
      a.bufferView = view(s.data(), s.size() * 2, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
      a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
    } else {
      a.bufferView = view(idx.data(), idx.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
      a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    }
    return push(a);
  }

  // A VEC3 morph accessor of `count` elements, zero but for `values` at `at` (ascending);
  // `sparseIndicesView` < 0 writes the indices, else reuses that view.
  int sparseVec3(size_t count, const std::vector<uint32_t>& at, const std::vector<glm::vec3>& values, double scale,
                 bool minMax, int& sparseIndicesView) {
    tinygltf::Accessor a;
    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.type = TINYGLTF_TYPE_VEC3;
    a.count = count;
    if (at.empty()) {
      if (minMax) a.minValues = a.maxValues = {0.0, 0.0, 0.0};
      return push(a);
    }
    std::vector<float> f(values.size() * 3);
    for (size_t i = 0; i < values.size(); ++i)
      for (int c = 0; c < 3; ++c) f[3 * i + c] = float(values[i][c] * scale);
    const bool shortIdx = count <= 65535;
    if (sparseIndicesView < 0) {
      if (shortIdx) {
        std::vector<uint16_t> s(at.begin(), at.end());
        sparseIndicesView = view(s.data(), s.size() * 2, 0);
      } else {
        sparseIndicesView = view(at.data(), at.size() * 4, 0);
      }
    }
    a.sparse.isSparse = true;
    a.sparse.count = int(at.size());
    a.sparse.indices.bufferView = sparseIndicesView;
    a.sparse.indices.byteOffset = 0;
    a.sparse.indices.componentType =
        shortIdx ? TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT : TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    a.sparse.values.bufferView = view(f.data(), f.size() * 4, 0);
    a.sparse.values.byteOffset = 0;
    if (minMax) {
      bounds(f, a);
      for (int c = 0; c < 3; ++c) {  // the zeros of the vertices not listed count too
        if (at.size() < count) a.minValues[c] = std::min(a.minValues[c], 0.0);
        if (at.size() < count) a.maxValues[c] = std::max(a.maxValues[c], 0.0);
      }
    }
    return push(a);
  }

 private:
  static void bounds(const std::vector<float>& f, tinygltf::Accessor& a) {
    a.minValues = {1e300, 1e300, 1e300};
    a.maxValues = {-1e300, -1e300, -1e300};
    for (size_t i = 0; i + 2 < f.size(); i += 3)
      for (int c = 0; c < 3; ++c) {
        a.minValues[c] = std::min(a.minValues[c], double(f[i + c]));
        a.maxValues[c] = std::max(a.maxValues[c], double(f[i + c]));
      }
    if (f.empty()) a.minValues = a.maxValues = {0.0, 0.0, 0.0};
  }
  int push(const tinygltf::Accessor& a) {
    model.accessors.push_back(a);
    return int(model.accessors.size() - 1);
  }
};

}  // namespace

void writeGlb(const ImportedAsset& asset, const std::string& path) {
  GlbBuilder b;
  tinygltf::Model& m = b.model;
  for (const ImportedMaterial& im : asset.materials) {
    tinygltf::Material mat;
    mat.name = im.name;
    mat.pbrMetallicRoughness.baseColorFactor = {im.baseColor.r, im.baseColor.g, im.baseColor.b, 1.0};
    mat.pbrMetallicRoughness.metallicFactor = 0.0;
    mat.pbrMetallicRoughness.roughnessFactor = 0.5;
    m.materials.push_back(mat);
  }
  tinygltf::Value::Array names;
  for (const std::string& n : asset.morphNames) names.emplace_back(n);
  tinygltf::Scene scene;
  for (const ImportedPart& part : asset.parts) {
    const MeshData& d = part.mesh;
    const size_t nv = d.positions.size();
    for (uint32_t i : d.indices)
      if (i >= nv) meshio::fail(path, "part '" + part.name + "' has an index out of range; not written");
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    prim.material = part.material >= 0 && size_t(part.material) < asset.materials.size() ? part.material : -1;
    prim.attributes["POSITION"] = b.vec3(d.positions, kMetresPerMm, true);
    if (d.normals.size() == nv) prim.attributes["NORMAL"] = b.vec3(d.normals, 1.0, false);
    if (d.uvs.size() == nv) prim.attributes["TEXCOORD_0"] = b.vec2(d.uvs);
    prim.indices = b.indices(d.indices, nv);
    const bool withNormals = prim.attributes.count("NORMAL") > 0;
    for (size_t t = 0; t < asset.morphNames.size(); ++t) {
      const MorphTarget* mt = nullptr;
      for (const MorphTarget& x : d.morphs)
        if (x.target == int(t)) mt = &x;
      static const std::vector<uint32_t> none;
      static const std::vector<glm::vec3> noValues;
      const auto& at = mt ? mt->indices : none;
      for (uint32_t i : at)
        if (i >= nv)
          meshio::fail(path, "part '" + part.name + "' blendshape '" + asset.morphNames[t] + "' moves vertex " +
                                 std::to_string(i) + ", out of range; not written");
      int sparseIdx = -1;
      std::map<std::string, int> target;
      target["POSITION"] = b.sparseVec3(nv, at, mt ? mt->deltaPositions : noValues, kMetresPerMm, true, sparseIdx);
      if (withNormals && (!mt || mt->deltaNormals.size() == at.size()))
        target["NORMAL"] = b.sparseVec3(nv, mt && !mt->deltaNormals.empty() ? at : none,
                                        mt ? mt->deltaNormals : noValues, 1.0, false, sparseIdx);
      prim.targets.push_back(std::move(target));
    }
    tinygltf::Mesh mesh;
    mesh.name = part.name;
    mesh.primitives.push_back(std::move(prim));
    if (!asset.morphNames.empty()) {
      mesh.weights.assign(asset.morphNames.size(), 0.0);
      tinygltf::Value::Object extras;
      extras["targetNames"] = tinygltf::Value(names);
      mesh.extras = tinygltf::Value(extras);
    }
    m.meshes.push_back(std::move(mesh));
    tinygltf::Node node;
    node.name = part.name;
    node.mesh = int(m.meshes.size() - 1);
    m.nodes.push_back(std::move(node));
    scene.nodes.push_back(int(m.nodes.size() - 1));
  }
  m.scenes.push_back(scene);
  m.defaultScene = 0;
  if (m.buffers[0].data.empty()) m.buffers.clear();

  std::stringstream s;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&m, s, false, true)) meshio::fail(path, "glTF serialisation failed");
  writeFileAtomically(path, s.str());
}

}  // namespace eyetooth
